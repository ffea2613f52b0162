add_test(NAME slung_version_flag COMMAND slung --version)
set_tests_properties(slung_version_flag PROPERTIES PASS_REGULAR_EXPRESSION "^slung ${PROJECT_VERSION}\n$")

# Slung as an installed package: install into a prefix under the build tree,
# then find_package(Slung) from outside the tree (label integration). Not in a
# sanitizer build: its libraries need -fsanitize, which the package does not export.
if(SLUNG_SANITIZE)
  return()
endif()
set(_prefix ${CMAKE_BINARY_DIR}/install-test/prefix)
set(_work ${CMAKE_BINARY_DIR}/install-test)

add_test(NAME install_into_prefix
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR} ${_prefix} ${PROJECT_VERSION})
set_tests_properties(install_into_prefix PROPERTIES FIXTURES_SETUP slung_install LABELS integration)

add_test(NAME install_custom_controller_example
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/example_test.sh ${_prefix} ${_work}
                 ${PROJECT_SOURCE_DIR}/examples/custom_controller "${CMAKE_CXX_COMPILER_LAUNCHER}")

# find_package(Slung): accepted, or refused with the reason.
# name, PROBE_CASE, requested version, expected outcome, regex on the output
set(_consumer_cases
  "install_find_package_ok|ok|0.3|ok|probe: found Slung ${PROJECT_VERSION}"
  "install_version_rejects_newer_minor|ok|0.${PROJECT_VERSION_MINOR}9|fail|version: ${PROJECT_VERSION}"
  "install_version_rejects_older_minor|ok|0.2|fail|version: ${PROJECT_VERSION}"
  "install_rejects_ndebug_in_release_flags|release_default|0.3|fail|Slung: NDEBUG is defined \\(CMAKE_CXX_FLAGS_RELEASE = \"-O3 -DNDEBUG\"\\)"
  "install_rejects_ndebug_directory_definition|directory_definition|0.3|fail|Slung: NDEBUG is defined \\(directory COMPILE_DEFINITIONS contains \"NDEBUG\"\\)"
  "install_rejects_ndebug_target_definition|target_definition|0.3|fail|Slung: NDEBUG is defined \\(target probe is compiled with the definition \"NDEBUG\"\\)"
  "install_rejects_sundials_next_to_slung|sundials|0.3|fail|Slung: SUNDIALS is linked next to Slung \\(the target SUNDIALS::cvode exists\\)")
foreach(_case IN LISTS _consumer_cases)
  string(REPLACE "|" ";" _fields "${_case}")
  list(GET _fields 0 _name)
  list(GET _fields 1 _probe)
  list(GET _fields 2 _request)
  list(GET _fields 3 _expect)
  list(GET _fields 4 _regex)
  add_test(NAME ${_name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.sh ${_prefix} ${_work} ${_probe} ${_request}
                   ${_expect} ${_regex})
  list(APPEND _consumer_tests ${_name})
endforeach()
set_tests_properties(install_custom_controller_example ${_consumer_tests} PROPERTIES
                     FIXTURES_REQUIRED slung_install LABELS integration)
