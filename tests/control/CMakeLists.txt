# tests for control
foreach(name control_configuration_test path_test virtual_control_law_test attitude_test
             path_following_controller_test theorem1_test px4_attitude_test
             continuous_attitude_test switch_guard_test)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE slung_control GTest::gtest_main GTest::gmock)
  gtest_discover_tests(${name})
endforeach()

add_executable(closed_loop_test closed_loop_test.cc)
target_link_libraries(closed_loop_test PRIVATE slung_control slung_estimation slung_primitives
                      slung_plant GTest::gtest_main)
gtest_discover_tests(closed_loop_test)
