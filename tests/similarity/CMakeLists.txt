vp_test(test_similarity_registration
  SOURCES test_registration.cpp test_sphere_interpolation.cpp test_spherical_harmonics.cpp
          test_dissimilarity.cpp test_so3_correlation.cpp test_aligned_sphere.cpp
          test_band_invariants.cpp
  LIBS vp_similarity LABELS unit)
# The same tests through the scalar kernels (the twins of the AVX2 ones the CPU would pick).
add_test(NAME test_similarity_registration_scalar COMMAND test_similarity_registration)
set_tests_properties(test_similarity_registration_scalar PROPERTIES
  ENVIRONMENT VP_SCALAR_KERNELS=1 LABELS unit TIMEOUT 600)
vp_test(test_similarity_descriptor
  SOURCES test_descriptor.cpp test_retrieval_metrics.cpp test_compute_descriptor.cpp
          test_shape_families.cpp
  LIBS vp_similarity LABELS unit)
find_package(nlohmann_json 3 REQUIRED)
vp_test(test_similarity_cli SOURCES test_similarity_cli.cpp
  LIBS vp_similarity vp_render nlohmann_json::nlohmann_json LABELS integration)
add_dependencies(test_similarity_cli viewpoint)
