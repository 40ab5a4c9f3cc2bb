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
