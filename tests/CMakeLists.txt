find_package(GTest REQUIRED)

# Real meshes of ../shared/data (absent on a fresh clone: tests that need them skip with a message),
# and the npm mesh packages converted to OBJ at build time.
set(VP_SHARED_DATA "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH "Folder of shared test meshes")
set(VP_TEST_DATA "${CMAKE_CURRENT_SOURCE_DIR}/data")
set(VP_NPM_MODULES "${PROJECT_SOURCE_DIR}/client/web/node_modules")
set(VP_GENERATED_DATA "${PROJECT_BINARY_DIR}/data")

add_library(vp_test_support STATIC support/test_paths.cpp support/run_viewpoint.cpp)
target_include_directories(vp_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(vp_test_support PRIVATE
  VP_SHARED_DATA="${VP_SHARED_DATA}" VP_TEST_DATA="${VP_TEST_DATA}"
  VP_GENERATED_DATA="${VP_GENERATED_DATA}" VP_BINARY_DIR="${PROJECT_BINARY_DIR}")
target_link_libraries(vp_test_support PUBLIC GTest::gtest PRIVATE vp_warnings)

# The npm packages `bunny` and `teapot` as OBJ files in build/data (skipped when npm modules are absent).
if(EXISTS ${VP_NPM_MODULES}/bunny AND EXISTS ${VP_NPM_MODULES}/teapot)
  add_custom_command(OUTPUT ${VP_GENERATED_DATA}/bunny.obj ${VP_GENERATED_DATA}/teapot.obj
    COMMAND ${CMAKE_COMMAND} -E make_directory ${VP_GENERATED_DATA}
    COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/support/npm_mesh_to_obj.js ${VP_NPM_MODULES} ${VP_GENERATED_DATA}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/npm_mesh_to_obj.js
    COMMENT "Converting npm bunny/teapot to OBJ")
  add_custom_target(vp_npm_meshes ALL DEPENDS ${VP_GENERATED_DATA}/bunny.obj ${VP_GENERATED_DATA}/teapot.obj)
endif()

# vp_test(NAME SOURCES a.cpp b.cpp LIBS vp_x LABELS unit [TIMEOUT s])
function(vp_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} vp_test_support GTest::gtest_main vp_warnings)
  add_test(NAME ${name} COMMAND ${name})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 600)
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT})
  foreach(label ${ARG_LABELS})
    set_property(GLOBAL APPEND PROPERTY VP_TESTS_LABELLED_${label} ${name})
  endforeach()
endfunction()

file(GLOB vp_test_dirs CONFIGURE_DEPENDS LIST_DIRECTORIES true RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${vp_test_dirs})
  if(IS_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${dir} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# vp_tests_LABEL builds exactly what the tests of that label run (with their tools, through
# add_dependencies): the sanitizer builds compile nothing their test runs do not need.
foreach(label unit integration sanitize tsan)
  get_property(labelled GLOBAL PROPERTY VP_TESTS_LABELLED_${label})
  add_custom_target(vp_tests_${label})
  if(labelled)
    add_dependencies(vp_tests_${label} ${labelled})
  endif()
endforeach()
