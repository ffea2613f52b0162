# tests for framework

add_executable(sundials_test sundials_test.cc)
target_link_libraries(sundials_test PRIVATE slung_sundials GTest::gtest_main)
gtest_discover_tests(sundials_test)

add_executable(simbody_sundials_coexistence_test simbody_sundials_coexistence_test.cc)
target_include_directories(simbody_sundials_coexistence_test PRIVATE ${Simbody_INCLUDE_DIR})
target_link_libraries(simbody_sundials_coexistence_test
  PRIVATE slung_sundials ${Simbody_LIBRARIES} ${CMAKE_DL_LIBS} GTest::gtest_main)
gtest_discover_tests(simbody_sundials_coexistence_test)
