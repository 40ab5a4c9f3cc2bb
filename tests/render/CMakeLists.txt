vp_test(test_render SOURCES test_render.cpp test_bitmap_font.cpp LIBS vp_render LABELS unit)
