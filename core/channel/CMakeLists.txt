vp_stage(channel
  SOURCES information.cpp channel.cpp viewpoint_measures.cpp merged_viewpoint.cpp reversed_channel.cpp
          channel_analysis.cpp clustered_channel.cpp patch_unstability.cpp
  DEPS vp_visibility TBB::tbb)
