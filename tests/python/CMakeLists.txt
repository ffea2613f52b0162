# python/slung (Debian's python3, h5py, numpy, pandas) on the viewer fixtures.
add_test(NAME python_slung_test
         COMMAND /usr/bin/python3 -m unittest -v test_slung_package
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python_slung_test PROPERTIES
  FIXTURES_REQUIRED viewer_data LABELS integration
  ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/python;SLUNG_FIXTURES=${SLUNG_VIEWER_FIXTURES};SLUNG_BINARY=$<TARGET_FILE:slung>")
# The loader and the plot scripts on crafted and damaged files (pytest); the
# tests craft their files in a tmp dir, and damage one run of the slung binary.
add_test(NAME python_loader_errors_test
         COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider
                 test_loader_errors.py test_campaign_errors.py
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python_loader_errors_test PROPERTIES
  LABELS integration TIMEOUT 300
  ENVIRONMENT "PYTHONPATH=${PROJECT_SOURCE_DIR}/python;PYTHONDONTWRITEBYTECODE=1;SLUNG_BINARY=$<TARGET_FILE:slung>")
