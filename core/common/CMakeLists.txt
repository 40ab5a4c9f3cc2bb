vp_stage(common SOURCES error.cpp)
