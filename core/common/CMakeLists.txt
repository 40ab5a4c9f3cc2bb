vp_stage(common SOURCES error.cpp huge_pages.cpp)
