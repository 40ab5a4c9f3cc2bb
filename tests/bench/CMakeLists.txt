# Every bench_*.cpp is a program that prints its figures (run by `make bench` through run.sh).
if(NOT VP_BENCH)
  return()
endif()
# What the programs share: timing and memory, collection figures, synthetic descriptors.
add_library(vp_bench_support STATIC bench_support.cpp collection_figures.cpp
            synthetic_collection.cpp)
target_include_directories(vp_bench_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(vp_bench_support PRIVATE VP_SHARED_DATA="${VP_SHARED_DATA}"
                           VP_GENERATED_DATA="${VP_GENERATED_DATA}")
target_link_libraries(vp_bench_support PUBLIC vp_similarity PRIVATE vp_warnings TBB::tbb)
file(GLOB vp_benches CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench_*.cpp)
list(REMOVE_ITEM vp_benches ${CMAKE_CURRENT_SOURCE_DIR}/bench_support.cpp)
foreach(src ${vp_benches})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_compile_definitions(${name} PRIVATE VP_SHARED_DATA="${VP_SHARED_DATA}" VP_GENERATED_DATA="${VP_GENERATED_DATA}")
  target_link_libraries(${name} PRIVATE vp_bench_support vp_warnings)
  foreach(stage common mesh sphere visibility channel selection saliency occlusion render similarity report pipeline)
    if(TARGET vp_${stage})
      target_link_libraries(${name} PRIVATE vp_${stage})
    endif()
  endforeach()
endforeach()
# The server's benchmarks link its library (store, index, query); bench_server runs the server
# itself as a child process (the integration tests' ServerProcess) and talks HTTP to it.
foreach(name bench_server bench_index)
  if(TARGET ${name} AND TARGET vp_server)
    target_link_libraries(${name} PRIVATE vp_server)
  endif()
endforeach()
if(TARGET bench_index AND TARGET vp_server)  # a graph on the server's low-band bound
  target_sources(bench_index PRIVATE bound_graph.cpp)
endif()
if(TARGET bench_server AND TARGET vp_server)  # (tests/server defines vp_server_test_support)
  target_link_libraries(bench_server PRIVATE vp_server_test_support)
  add_dependencies(bench_server viewpoint-server)
endif()
if(TARGET bench_multi_node AND TARGET vp_server)  # several nodes on a throwaway PostgreSQL cluster
  target_link_libraries(bench_multi_node PRIVATE vp_server vp_server_test_support
                        vp_postgres_cluster)
  add_dependencies(bench_multi_node viewpoint-server)
endif()
