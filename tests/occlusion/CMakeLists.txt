vp_test(test_hemisphere_occlusion SOURCES test_hemisphere_occlusion.cpp LIBS vp_occlusion LABELS unit)
vp_test(test_information_ambient_occlusion SOURCES test_information_ambient_occlusion.cpp
        LIBS vp_occlusion LABELS unit)
