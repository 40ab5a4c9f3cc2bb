vp_stage(sphere SOURCES viewpoint_sphere.cpp DEPS vp_common)
