vp_test(test_best_views SOURCES test_best_views.cpp LIBS vp_selection vp_saliency LABELS unit)
vp_test(test_tours SOURCES test_tours.cpp LIBS vp_selection LABELS unit)
vp_test(test_lazy_selection SOURCES test_lazy_selection.cpp LIBS vp_selection LABELS unit)
