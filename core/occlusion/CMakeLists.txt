vp_stage(occlusion
  SOURCES information_ambient_occlusion.cpp color_ambient_occlusion.cpp hemisphere_occlusion.cpp
          embree_ray_caster.cpp
  DEPS vp_channel vp_visibility
  PRIVATE_DEPS TBB::tbb)
