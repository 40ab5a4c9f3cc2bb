# Unit tests of the web client's pure modules (mesh reading, colour maps, report parsing), run by Node's
# built-in test runner against three.js from client/web/node_modules (skipped when it is absent).
find_program(VP_NODE node)
if(VP_NODE)
  add_test(NAME web_unit COMMAND ${VP_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/run.mjs)
  set_tests_properties(web_unit PROPERTIES LABELS unit TIMEOUT 120 SKIP_RETURN_CODE 77)
endif()
