vp_test(test_best_views SOURCES test_best_views.cpp LIBS vp_selection vp_saliency LABELS unit)
vp_test(test_tours SOURCES test_tours.cpp LIBS vp_selection LABELS unit)
