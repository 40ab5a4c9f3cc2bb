vp_test(test_sphere SOURCES test_sphere.cpp LIBS vp_sphere LABELS unit)
vp_test(test_mesh SOURCES test_mesh_load.cpp test_mesh_bad_input.cpp test_bounding_sphere.cpp
        test_mesh_ops.cpp test_read_stl.cpp test_ply_types.cpp test_canonical_obj.cpp LIBS vp_mesh
        LABELS unit)
vp_test(test_visibility SOURCES test_visibility.cpp test_row_compaction.cpp LIBS vp_visibility
        LABELS unit)
# The same tests through the scalar kernels (the twins of the vector ones the CPU would pick).
add_test(NAME test_visibility_scalar COMMAND test_visibility)
set_tests_properties(test_visibility_scalar PROPERTIES ENVIRONMENT VP_SCALAR_KERNELS=1 LABELS unit)
vp_test(test_channel SOURCES test_channel_identities.cpp test_channel_analytic.cpp test_subdivision.cpp
        test_polygon_clustering.cpp
        LIBS vp_channel LABELS unit)
vp_test(test_real_meshes SOURCES test_real_meshes.cpp LIBS vp_channel LABELS unit)
vp_test(test_cli_analyze SOURCES test_cli_analyze.cpp LIBS vp_mesh nlohmann_json::nlohmann_json LABELS unit)
add_dependencies(test_cli_analyze viewpoint)
