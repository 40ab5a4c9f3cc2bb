vp_test(test_mesh_saliency SOURCES test_mesh_saliency.cpp LIBS vp_saliency vp_mesh LABELS unit)
