vp_stage(selection
  SOURCES best_views.cpp least_score.cpp mutual_information_merge.cpp tours.cpp
          viewpoint_clustering.cpp
  DEPS vp_channel
  PRIVATE_DEPS TBB::tbb)
