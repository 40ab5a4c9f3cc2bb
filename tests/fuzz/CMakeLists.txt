# libFuzzer targets (clang only): `make fuzz` configures build-fuzz with VP_FUZZ=ON and runs them.
option(VP_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
if(NOT VP_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "VP_FUZZ needs clang (configure with -DCMAKE_CXX_COMPILER=clang++)")
endif()

add_custom_target(vp_fuzz_targets)

# One loader target per format hint, and one that sniffs.
foreach(format obj off ply stl gltf glb sniff)
  set(target fuzz_load_${format})
  add_executable(${target} fuzz_load_mesh.cpp)
  if(NOT format STREQUAL "sniff")
    target_compile_definitions(${target} PRIVATE VP_FUZZ_FORMAT="${format}")
  endif()
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(${target} PRIVATE vp_mesh vp_warnings)
  set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  add_dependencies(vp_fuzz_targets ${target})
endforeach()

add_executable(write_fuzz_seeds write_fuzz_seeds.cpp)
target_include_directories(write_fuzz_seeds PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(write_fuzz_seeds PRIVATE vp_mesh vp_warnings)
set_target_properties(write_fuzz_seeds PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_dependencies(vp_fuzz_targets write_fuzz_seeds)

# The server's request parsing (framing, request target, multipart uploads, JSON error answers), built from
# its plain-function sources so the target needs neither sockets nor the rest of the server.
set(vp_server_parsing ${PROJECT_SOURCE_DIR}/server/routes/target.cpp
    ${PROJECT_SOURCE_DIR}/server/routes/multipart.cpp ${PROJECT_SOURCE_DIR}/server/routes/responses.cpp
    ${PROJECT_SOURCE_DIR}/server/http/request_framing.cpp)
if(EXISTS ${PROJECT_SOURCE_DIR}/server/routes/target.cpp)
  add_executable(fuzz_request_parsing fuzz_request_parsing.cpp ${vp_server_parsing})
  target_include_directories(fuzz_request_parsing PRIVATE ${PROJECT_SOURCE_DIR}/server)
  target_compile_options(fuzz_request_parsing PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_request_parsing PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_request_parsing PRIVATE vp_common nlohmann_json::nlohmann_json vp_warnings)
  set_target_properties(fuzz_request_parsing PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  add_dependencies(vp_fuzz_targets fuzz_request_parsing)
endif()
