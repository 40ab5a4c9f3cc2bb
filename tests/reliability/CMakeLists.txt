vp_test(test_bad_corpus SOURCES test_bad_corpus.cpp bad_corpus.cpp LIBS vp_mesh LABELS unit
        TIMEOUT 300)
add_dependencies(test_bad_corpus viewpoint)
vp_test(test_pathological_input SOURCES test_pathological_input.cpp bad_corpus.cpp LIBS vp_mesh
        LABELS unit TIMEOUT 300)
add_dependencies(test_pathological_input viewpoint)
# Replaces operator new to measure allocations: incompatible with the sanitizers' allocator.
if(NOT VP_SANITIZE)
  vp_test(test_allocation_bound SOURCES test_allocation_bound.cpp bad_corpus.cpp LIBS vp_mesh
          LABELS unit)
endif()
# The server under hostile clients, over real HTTP on loopback (needs the server build).
if(TARGET vp_server)
  vp_test(test_server_hostile SOURCES test_server_hostile.cpp bad_corpus.cpp
          LIBS vp_server_test_support LABELS integration sanitize tsan TIMEOUT 900)
  add_dependencies(test_server_hostile viewpoint-server)
  vp_test(test_server_concurrency SOURCES test_server_concurrency.cpp bad_corpus.cpp
          LIBS vp_server_test_support LABELS integration sanitize tsan TIMEOUT 900)
  add_dependencies(test_server_concurrency viewpoint-server)
  vp_test(test_server_framing SOURCES test_server_framing.cpp LIBS vp_server_test_support
          LABELS integration sanitize tsan TIMEOUT 600)
  add_dependencies(test_server_framing viewpoint-server)
  vp_test(test_server_store_safety SOURCES test_server_store_safety.cpp
          LIBS vp_server_test_support LABELS integration sanitize TIMEOUT 600)
  add_dependencies(test_server_store_safety viewpoint-server)
endif()
# The thread sanitizer build's own configuration: a probe program and the test that runs it.
if(VP_SANITIZE MATCHES "thread")
  add_executable(tsan_probe tsan_probe.cpp)
  target_link_libraries(tsan_probe PRIVATE vp_common TBB::tbb vp_warnings)
  vp_test(test_tsan_probe SOURCES test_tsan_probe.cpp LABELS tsan TIMEOUT 300)
  target_compile_definitions(test_tsan_probe PRIVATE VP_TSAN_PROBE="$<TARGET_FILE:tsan_probe>"
                             VP_TSAN_SUPPRESSIONS="${PROJECT_SOURCE_DIR}/tests/tsan.supp")
  add_dependencies(test_tsan_probe tsan_probe)
endif()
