vp_stage(saliency
  SOURCES polygonal_dissimilarity.cpp mesh_saliency.cpp viewpoint_saliency.cpp
          extended_viewpoint_mutual_information.cpp
  DEPS vp_channel
  PRIVATE_DEPS TBB::tbb)
