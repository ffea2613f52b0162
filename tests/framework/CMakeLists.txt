# tests for framework

add_executable(primitives_test primitives_test.cc)
target_link_libraries(primitives_test PRIVATE slung_primitives GTest::gtest_main GTest::gmock)
gtest_discover_tests(primitives_test)

add_executable(simulator_test simulator_test.cc)
target_link_libraries(simulator_test PRIVATE slung_primitives GTest::gtest_main)
gtest_discover_tests(simulator_test)

add_executable(simulator_options_test simulator_options_test.cc)
target_link_libraries(simulator_options_test PRIVATE slung_systems GTest::gtest_main)
gtest_discover_tests(simulator_options_test)
add_executable(simulator_pause_test simulator_pause_test.cc)
target_link_libraries(simulator_pause_test PRIVATE slung_primitives GTest::gtest_main)
gtest_discover_tests(simulator_pause_test)

add_executable(sundials_test sundials_test.cc)
target_link_libraries(sundials_test PRIVATE slung_sundials GTest::gmock GTest::gtest_main)
gtest_discover_tests(sundials_test)
add_executable(erk_end_of_step_test erk_end_of_step_test.cc)
target_link_libraries(erk_end_of_step_test
  PRIVATE slung_primitives slung_sundials GTest::gmock GTest::gtest_main)
gtest_discover_tests(erk_end_of_step_test)

add_executable(simbody_sundials_coexistence_test simbody_sundials_coexistence_test.cc)
target_include_directories(simbody_sundials_coexistence_test PRIVATE ${Simbody_INCLUDE_DIR})
target_link_libraries(simbody_sundials_coexistence_test
  PRIVATE slung_sundials ${Simbody_LIBRARIES} ${CMAKE_DL_LIBS} GTest::gtest_main)
gtest_discover_tests(simbody_sundials_coexistence_test)

# slung_hdf5 tests (HDF5 files, logger; h5py cross-check through /usr/bin/python3).
add_executable(hdf5_file_test hdf5_file_test.cc)
target_link_libraries(hdf5_file_test PRIVATE slung_hdf5 GTest::gmock GTest::gtest_main)
target_compile_definitions(hdf5_file_test PRIVATE
  SLUNG_TEST_PROJECT_VERSION="${PROJECT_VERSION}" SLUNG_TEST_GIT_SHA="${SLUNG_GIT_SHA}")
gtest_discover_tests(hdf5_file_test)
add_executable(hdf5_logger_test hdf5_logger_test.cc)
target_link_libraries(hdf5_logger_test PRIVATE slung_hdf5 slung_primitives GTest::gmock GTest::gtest_main)
gtest_discover_tests(hdf5_logger_test)

add_executable(abstract_state_test abstract_state_test.cc)
target_link_libraries(abstract_state_test PRIVATE slung_systems GTest::gtest_main GTest::gmock)
gtest_discover_tests(abstract_state_test)

add_executable(leaf_system_test leaf_system_test.cc)
target_link_libraries(leaf_system_test PRIVATE slung_primitives GTest::gtest_main GTest::gmock)
gtest_discover_tests(leaf_system_test)

# The optimized serial N_Vector kernels against Debian's stock ones, bitwise.
# Built from the kernel source and SUNDIALS' static archive (slung_sundials
# hides both).
add_executable(serial_vector_ops_test serial_vector_ops_test.cc
  ${PROJECT_SOURCE_DIR}/src/sundials/serial_vector_ops.cc)
target_include_directories(serial_vector_ops_test PRIVATE
  ${PROJECT_SOURCE_DIR}/src/sundials ${SLUNG_SUNDIALS_INCLUDE_DIR})
target_link_libraries(serial_vector_ops_test PRIVATE
  ${SLUNG_SUNDIALS_nvecserial_ARCHIVE} m GTest::gtest_main)
gtest_discover_tests(serial_vector_ops_test)

# MemoryRecord, the in-memory RecordSink of in-process runs (the Python module).
add_executable(memory_record_test memory_record_test.cc)
target_link_libraries(memory_record_test PRIVATE slung_hdf5 slung_primitives GTest::gtest_main)
gtest_discover_tests(memory_record_test)

# name_value.h needs only the systems layer (no file format).
add_executable(name_value_test name_value_test.cc)
target_link_libraries(name_value_test PRIVATE slung_systems GTest::gtest_main)
gtest_discover_tests(name_value_test)
