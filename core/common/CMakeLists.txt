vp_stage(common SOURCES cpu_features.cpp error.cpp huge_pages.cpp thread_sanitizer.cpp PRIVATE_DEPS TBB::tbb)
if(VP_SANITIZE MATCHES "thread")
  target_compile_definitions(vp_common PRIVATE VP_THREAD_SANITIZER)
endif()
