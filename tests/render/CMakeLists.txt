vp_test(test_render SOURCES test_render.cpp LIBS vp_render LABELS unit)
