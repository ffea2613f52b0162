# tests for framework

add_executable(sundials_test sundials_test.cc)
target_link_libraries(sundials_test PRIVATE slung_sundials GTest::gtest_main)
gtest_discover_tests(sundials_test)
