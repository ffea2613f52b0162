# `slung view`: fixtures (real runs and a campaign directory, and the pages),
# the command line, and the pages in headless chromium. All label integration.
set(SLUNG_VIEWER_FIXTURES ${CMAKE_CURRENT_BINARY_DIR}/fixtures CACHE INTERNAL "")
add_test(NAME viewer_fixtures
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/make_fixtures.py
                 $<TARGET_FILE:slung> ${SLUNG_VIEWER_FIXTURES})
set_tests_properties(viewer_fixtures PROPERTIES FIXTURES_SETUP viewer_data LABELS integration)

add_test(NAME viewer_command_test
         COMMAND /usr/bin/python3 -m unittest -v test_view_command
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(viewer_command_test PROPERTIES
  FIXTURES_REQUIRED viewer_data LABELS integration
  ENVIRONMENT "SLUNG_FIXTURES=${SLUNG_VIEWER_FIXTURES};SLUNG_BINARY=$<TARGET_FILE:slung>")

add_test(NAME viewer_fault_test
         COMMAND /usr/bin/python3 -m unittest -v test_view_faults
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(viewer_fault_test PROPERTIES
  FIXTURES_REQUIRED viewer_data LABELS integration
  ENVIRONMENT "SLUNG_FIXTURES=${SLUNG_VIEWER_FIXTURES};SLUNG_BINARY=$<TARGET_FILE:slung>")

# chromium comes from the Debian archive (data/debian-packages.txt).
add_test(NAME viewer_browser_deps COMMAND ${PROJECT_SOURCE_DIR}/scripts/install-deps)
set_tests_properties(viewer_browser_deps PROPERTIES FIXTURES_SETUP viewer_browser LABELS integration)
add_test(NAME viewer_browser_test
         COMMAND node ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.cjs
                 ${SLUNG_VIEWER_NODE_DIR}/node_modules ${SLUNG_VIEWER_FIXTURES}/pages)
set_tests_properties(viewer_browser_test PROPERTIES
  FIXTURES_REQUIRED "viewer_data;viewer_browser" LABELS integration TIMEOUT 300)
