file(GLOB vp_cli_commands CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_*.cpp)
add_library(vp_cli_support STATIC arguments.cpp channel_options.cpp json_output.cpp)
target_include_directories(vp_cli_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vp_cli_support PUBLIC vp_channel vp_pipeline nlohmann_json::nlohmann_json PRIVATE vp_warnings)

add_executable(viewpoint main.cpp commands.cpp similarity_cli.cpp ${vp_cli_commands})
target_compile_definitions(viewpoint PRIVATE VP_VERSION="${PROJECT_VERSION}")
target_link_libraries(viewpoint PRIVATE vp_cli_support vp_warnings)
# Every core stage the subcommands use.
foreach(stage selection saliency occlusion render similarity report pipeline)
  if(TARGET vp_${stage})
    target_link_libraries(viewpoint PRIVATE vp_${stage})
  endif()
endforeach()

# The remote side (upload, query, report) talks to viewpoint-server over HTTP.
find_package(Boost 1.74 REQUIRED)
add_library(vp_http_client STATIC http_client.cpp remote.cpp)
target_include_directories(vp_http_client PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vp_http_client PUBLIC vp_cli_support vp_common Boost::headers Threads::Threads PRIVATE vp_warnings)
target_link_libraries(viewpoint PRIVATE vp_http_client)
