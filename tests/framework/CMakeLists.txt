# tests for framework

add_executable(primitives_test primitives_test.cc)
target_link_libraries(primitives_test PRIVATE slung_primitives GTest::gtest_main)
gtest_discover_tests(primitives_test)

add_executable(simulator_test simulator_test.cc)
target_link_libraries(simulator_test PRIVATE slung_primitives GTest::gtest_main)
gtest_discover_tests(simulator_test)

add_executable(sundials_test sundials_test.cc)
target_link_libraries(sundials_test PRIVATE slung_sundials GTest::gtest_main)
gtest_discover_tests(sundials_test)

add_executable(simbody_sundials_coexistence_test simbody_sundials_coexistence_test.cc)
target_include_directories(simbody_sundials_coexistence_test PRIVATE ${Simbody_INCLUDE_DIR})
target_link_libraries(simbody_sundials_coexistence_test
  PRIVATE slung_sundials ${Simbody_LIBRARIES} ${CMAKE_DL_LIBS} GTest::gtest_main)
gtest_discover_tests(simbody_sundials_coexistence_test)
