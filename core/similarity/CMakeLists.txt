vp_stage(similarity
  SOURCES rotation.cpp sphere_interpolation.cpp registration_kernels.cpp registration_plan.cpp
          registration.cpp descriptor.cpp compute_descriptor.cpp dissimilarity.cpp
          spherical_harmonics.cpp spherical_harmonic_fit.cpp wigner_d.cpp so3_correlation.cpp
          retrieval_metrics.cpp shape_families.cpp
          descriptor_cache.cpp sphere_kind.cpp scale_normalization.cpp harmonic_signature.cpp band_invariants.cpp
          cross_validation.cpp shape_distribution.cpp sphere_weights.cpp correlation_grid_kernels.cpp aligned_sphere.cpp
  DEPS vp_sphere vp_channel vp_saliency)
