# slung._core: the Python extension of `import slung` (pybind11 from Debian),
# built next to a copy of the pure-Python package in build/python/slung, so
# that PYTHONPATH=build/python imports the whole package. It links the slung
# libraries (SUNDIALS only through libslung_sundials.so) and is compiled with
# the project's flags (no NDEBUG: the experiments include Simbody headers).
# Not in a sanitizer build: python3 would have to preload the sanitizer runtimes.
if(SLUNG_SANITIZE)
  return()
endif()

include(GNUInstallDirs)
set(Python_EXECUTABLE /usr/bin/python3)
find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)

set(SLUNG_PYTHON_DIR ${CMAKE_BINARY_DIR}/python CACHE INTERNAL "the importable package in the build tree")
pybind11_add_module(slung_python MODULE NO_EXTRAS
  core_module.cc
  py_outer_loop.cc
  py_outer_loop_binding.cc
  rollout.cc
  env_session.cc
  record_convert.cc
  worker_pool.cc
)
set_target_properties(slung_python PROPERTIES
  OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${SLUNG_PYTHON_DIR}/slung
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(slung_python PRIVATE slung_experiments Threads::Threads)

# The pure-Python part, copied when it changes.
file(GLOB _slung_py CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/python/slung/*.py)
set(_copied)
foreach(_file IN LISTS _slung_py)
  get_filename_component(_name ${_file} NAME)
  add_custom_command(OUTPUT ${SLUNG_PYTHON_DIR}/slung/${_name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${_file} ${SLUNG_PYTHON_DIR}/slung/${_name}
                     DEPENDS ${_file})
  list(APPEND _copied ${SLUNG_PYTHON_DIR}/slung/${_name})
endforeach()
add_custom_target(slung_python_files ALL DEPENDS ${_copied})
add_dependencies(slung_python slung_python_files)

# Installed where Debian's python3 looks: lib/python3.X/dist-packages is on
# its path under both /usr and /usr/local. The module finds
# libslung_sundials.so in the prefix's lib/ and HDF5 where it was linked.
set(SLUNG_PYTHON_INSTALL_DIR "" CACHE STRING
    "where the slung package is installed, relative to the prefix (empty: lib/python3.X/dist-packages)")
set(_site ${SLUNG_PYTHON_INSTALL_DIR})
if(NOT _site)
  set(_site lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages)
endif()
set_target_properties(slung_python PROPERTIES
  INSTALL_RPATH "$ORIGIN/../../../../${CMAKE_INSTALL_LIBDIR}"
  INSTALL_RPATH_USE_LINK_PATH ON)
install(TARGETS slung_python LIBRARY DESTINATION ${_site}/slung)
install(FILES ${_slung_py} DESTINATION ${_site}/slung)
