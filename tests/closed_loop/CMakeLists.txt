# Closed-loop and plant-agreement tests of whole experiments (in memory).
foreach(name sec5_test hover_test plant_agreement_test)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE slung_experiments GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1200)
endforeach()
