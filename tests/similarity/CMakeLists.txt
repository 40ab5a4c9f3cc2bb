vp_test(test_similarity_registration
  SOURCES test_registration.cpp test_sphere_interpolation.cpp test_spherical_harmonics.cpp
          test_dissimilarity.cpp
  LIBS vp_similarity LABELS unit)
vp_test(test_similarity_descriptor
  SOURCES test_descriptor.cpp test_retrieval_metrics.cpp test_compute_descriptor.cpp
          test_shape_families.cpp
  LIBS vp_similarity LABELS unit)
find_package(nlohmann_json 3 REQUIRED)
vp_test(test_similarity_cli SOURCES test_similarity_cli.cpp
  LIBS vp_similarity nlohmann_json::nlohmann_json LABELS integration)
add_dependencies(test_similarity_cli viewpoint)
