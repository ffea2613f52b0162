# python/slung (Debian's python3, h5py, numpy, pandas) on the viewer fixtures.
add_test(NAME python_slung_test
         COMMAND /usr/bin/python3 -m unittest -v test_slung_package
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python_slung_test PROPERTIES
  FIXTURES_REQUIRED viewer_data LABELS integration
  ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/python;SLUNG_FIXTURES=${SLUNG_VIEWER_FIXTURES};SLUNG_BINARY=$<TARGET_FILE:slung>")
