# viewpoint-server: HTTP (Boost.Beast), routes, store (SQLite or PostgreSQL), index (FLANN), jobs. Everything but
# main.cpp is a library, so handler and store tests link it without sockets.
if(NOT TARGET vp_pipeline)
  message(STATUS "viewpoint-server skipped: core/pipeline (and core/similarity) not available")
  return()
endif()
find_package(Boost 1.74 REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(spdlog REQUIRED)
find_library(VP_LZ4_LIBRARY lz4 REQUIRED)  # FLANN's headers reference LZ4 (index serialization)
find_path(VP_FLANN_INCLUDE flann/flann.hpp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(VP_PQXX REQUIRED IMPORTED_TARGET libpqxx)  # the PostgreSQL store (libpqxx-dev)

include(store/embed_migrations.cmake)
set(vp_migrations_cpp ${CMAKE_CURRENT_BINARY_DIR}/embedded_migrations.cpp)
vp_embed_migrations(${PROJECT_SOURCE_DIR}/schema/sql ${vp_migrations_cpp})
set(vp_postgres_migrations_cpp ${CMAKE_CURRENT_BINARY_DIR}/embedded_postgres_migrations.cpp)
vp_embed_migrations(${PROJECT_SOURCE_DIR}/schema/sql/postgresql ${vp_postgres_migrations_cpp}
                    embedded_postgres_migrations store/postgres_migrations.h)

add_library(vp_server STATIC
  settings.cpp
  http/http_server.cpp http/request_framing.cpp
  routes/router.cpp routes/responses.cpp routes/target.cpp routes/multipart.cpp
  routes/model_json.cpp routes/model_pages.cpp routes/model_routes.cpp routes/query_routes.cpp routes/report_routes.cpp
  routes/ops_routes.cpp routes/static_routes.cpp routes/compare_routes.cpp
  store/database.cpp store/database_identity.cpp store/migrations.cpp store/store.cpp
  store/sqlite_store.cpp store/background_check.cpp store/disk_reserve.cpp store/content_hash.cpp
  store/open_store.cpp
  store/postgres_connection.cpp store/postgres_store.cpp store/postgres_migrations.cpp
  store/postgres_notifications.cpp
  ${vp_migrations_cpp} ${vp_postgres_migrations_cpp}
  index/feature_distance.cpp index/feature_index.cpp index/model_index.cpp index/prepare_index.cpp index/index_follower.cpp
  jobs/worker_pool.cpp jobs/ingestion_job.cpp jobs/geometry_ply.cpp jobs/thumbnail_job.cpp
  jobs/job_claimer.cpp jobs/parsed_uploads.cpp
  query/similarity_search.cpp query/low_band_bound.cpp query/grid_screen.cpp
  ops/metrics.cpp ops/access_log.cpp)
target_include_directories(vp_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(vp_server SYSTEM PRIVATE ${VP_FLANN_INCLUDE})
target_compile_definitions(vp_server PUBLIC BOOST_ASIO_NO_DEPRECATED
  PRIVATE VP_DEFAULT_WEB_ROOT="${PROJECT_SOURCE_DIR}/client/web")
target_link_libraries(vp_server
  PUBLIC vp_pipeline vp_similarity vp_report Boost::headers SQLite::SQLite3 nlohmann_json::nlohmann_json
         spdlog::spdlog Threads::Threads TBB::tbb PkgConfig::VP_PQXX
  PRIVATE vp_warnings ${VP_LZ4_LIBRARY})

add_executable(viewpoint-server main.cpp)
target_compile_definitions(viewpoint-server PRIVATE VP_VERSION="${PROJECT_VERSION}")
target_link_libraries(viewpoint-server PRIVATE vp_server vp_warnings)

add_executable(viewpoint-samples tools/write_samples.cpp)
target_link_libraries(viewpoint-samples PRIVATE vp_mesh vp_warnings)
