# Each stage of the one-way flow is its own library; a stage links only the stages before it, so an
# include in the wrong direction fails to link. Headers are included as "stage/file.h".
function(vp_stage name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(vp_${name} STATIC ${ARG_SOURCES})
  target_include_directories(vp_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_link_libraries(vp_${name} PUBLIC ${ARG_DEPS} PRIVATE vp_warnings ${ARG_PRIVATE_DEPS})
endfunction()

# In data-flow order.
foreach(stage common mesh sphere visibility channel selection saliency occlusion render similarity report pipeline)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/CMakeLists.txt)
    add_subdirectory(${stage})
  endif()
endforeach()
