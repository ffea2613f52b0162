# tests for control
foreach(name control_configuration_test path_test virtual_control_law_test attitude_test
             path_following_controller_test)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE slung_control GTest::gtest_main GTest::gmock)
  gtest_discover_tests(${name})
endforeach()
