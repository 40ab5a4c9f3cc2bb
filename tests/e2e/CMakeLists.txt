# The web client end to end in headless Chromium against a real viewpoint-server (skipped when the
# server, Chromium or the npm packages are missing). Screenshots go to build/e2e-artifacts.
find_program(VP_NODE node)
if(VP_NODE)
  add_test(NAME e2e_web COMMAND ${VP_NODE} ${CMAKE_CURRENT_SOURCE_DIR}/run.js
    ${PROJECT_BINARY_DIR}/bin/viewpoint-server ${PROJECT_BINARY_DIR}/e2e-artifacts)
  set_tests_properties(e2e_web PROPERTIES LABELS e2e TIMEOUT 900 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
endif()
