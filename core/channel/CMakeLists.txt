vp_stage(channel
  SOURCES information.cpp channel.cpp viewpoint_measures.cpp merged_viewpoint.cpp reversed_channel.cpp
          channel_analysis.cpp
  DEPS vp_visibility TBB::tbb)
