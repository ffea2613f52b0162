# tests for estimation
foreach(name ude_estimator_test disturbance_truth_test)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE slung_estimation slung_control slung_plant GTest::gtest_main)
  gtest_discover_tests(${name})
endforeach()
