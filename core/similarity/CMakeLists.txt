vp_stage(similarity
  SOURCES rotation.cpp sphere_interpolation.cpp registration_kernels.cpp registration_plan.cpp
          registration.cpp descriptor.cpp compute_descriptor.cpp dissimilarity.cpp
          spherical_harmonics.cpp prefilter_features.cpp retrieval_metrics.cpp shape_families.cpp
          descriptor_cache.cpp aligned_sphere.cpp
  DEPS vp_sphere vp_channel vp_saliency)
