# `import slung` from build/python (the C++ core, slung._core): one ctest per
# pytest file, against the `slung` binary of this build.
if(NOT TARGET slung_python)
  return()
endif()
foreach(_file test_module_config test_module_run test_module_rollout test_module_outer_loop test_env test_env_vector)
  add_test(NAME python_${_file}
           COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${_file}.py
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python_${_file} PROPERTIES
    LABELS integration TIMEOUT 300
    ENVIRONMENT "PYTHONPATH=${SLUNG_PYTHON_DIR};PYTHONDONTWRITEBYTECODE=1;SLUNG_BINARY=$<TARGET_FILE:slung>")
endforeach()
