vp_stage(selection
  SOURCES best_views.cpp viewpoint_clustering.cpp tours.cpp
  DEPS vp_channel
  PRIVATE_DEPS TBB::tbb)
