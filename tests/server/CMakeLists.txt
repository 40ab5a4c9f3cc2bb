# viewpoint-server: handler, store and index tests without sockets (unit), and the server over real
# HTTP on loopback (integration).
if(NOT TARGET vp_server)
  return()
endif()
add_library(vp_server_test_support STATIC server_fixture.cpp server_process.cpp database_file.cpp
            model_pages_check.cpp yaml_subset.cpp)
target_include_directories(vp_server_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vp_server_test_support PUBLIC vp_server vp_http_client vp_test_support
                      GTest::gtest PRIVATE vp_warnings)

vp_test(test_server_store SOURCES test_store.cpp LIBS vp_server_test_support LABELS unit)
vp_test(test_server_index SOURCES test_feature_index.cpp test_similarity_search.cpp test_grid_screen.cpp
        LIBS vp_server_test_support LABELS unit)
# The prefilter and the grid screen through the scalar twins of their kernels.
add_test(NAME test_server_index_scalar
         COMMAND test_server_index --gtest_filter=FeatureDistance.*:FeatureIndex.*:GridScreen.LargestGridValues*)
set_tests_properties(test_server_index_scalar PROPERTIES ENVIRONMENT VP_SCALAR_KERNELS=1
                     LABELS unit)
vp_test(test_server_routes SOURCES test_routes.cpp test_parsed_uploads.cpp
        LIBS vp_server_test_support LABELS unit)
vp_test(test_server_parsing SOURCES test_request_parsing.cpp LIBS vp_server_test_support LABELS unit)
vp_test(test_server_openapi SOURCES test_openapi.cpp LIBS vp_server_test_support LABELS unit)
vp_test(test_server_http SOURCES test_http_integration.cpp LIBS vp_server_test_support
        LABELS integration sanitize tsan TIMEOUT 900)
add_dependencies(test_server_http viewpoint-server viewpoint)
vp_test(test_server_heavy SOURCES test_heavy_requests.cpp LIBS vp_server_test_support
        LABELS integration TIMEOUT 600)
add_dependencies(test_server_heavy viewpoint-server)
# Recall of /similar against exhaustive=true on the real meshes of ../shared/data (skips without).
vp_test(test_server_real_recall SOURCES test_real_recall.cpp LIBS vp_server_test_support
        LABELS integration TIMEOUT 300)
add_dependencies(test_server_real_recall viewpoint-server)
vp_test(test_help_and_version SOURCES test_help_and_version.cpp LIBS vp_server_test_support
        LABELS unit)
add_dependencies(test_help_and_version viewpoint-server viewpoint)
vp_test(test_dockerfile SOURCES test_dockerfile.cpp LABELS unit)
# The API contract under Redocly's recommended rules, warnings as errors.
find_program(VP_NODE node)
if(VP_NODE)
  add_test(NAME openapi_lint COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/openapi_lint.sh ${PROJECT_SOURCE_DIR})
  set_tests_properties(openapi_lint PROPERTIES LABELS unit TIMEOUT 120 SKIP_RETURN_CODE 77)
endif()
# The PostgreSQL store and several nodes on one database, against a throwaway cluster
# (postgres_cluster.h; skipped with the reason when PostgreSQL cannot be started).
add_library(vp_postgres_cluster STATIC postgres_cluster.cpp)
target_link_libraries(vp_postgres_cluster PUBLIC vp_server PRIVATE vp_test_support vp_warnings)
vp_test(test_postgres_store SOURCES test_postgres_store.cpp
        LIBS vp_server_test_support vp_postgres_cluster LABELS postgres TIMEOUT 300)
vp_test(test_multi_node SOURCES test_multi_node.cpp
        LIBS vp_server_test_support vp_postgres_cluster LABELS postgres integration TIMEOUT 400)
add_dependencies(test_multi_node viewpoint-server)
