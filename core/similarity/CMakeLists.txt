vp_stage(similarity
  SOURCES rotation.cpp sphere_interpolation.cpp registration_kernels.cpp registration_plan.cpp
          registration.cpp descriptor.cpp
          dissimilarity.cpp spherical_harmonics.cpp retrieval_metrics.cpp
  DEPS vp_sphere)
