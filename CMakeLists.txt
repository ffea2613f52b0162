cmake_minimum_required(VERSION 3.22)
# The one place of Slung's version: `slung --version`, the HDF5 attribute
# slung_version, slung/version.h and SlungConfigVersion.cmake all read it.
project(slung VERSION 0.3.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Debian's Simbody is built without NDEBUG and its headers change class layouts
# under #ifndef NDEBUG (StateImpl.h): any translation unit that includes Simbody
# and defines NDEBUG corrupts memory. Optimize, but never define NDEBUG.
set(CMAKE_CXX_FLAGS_RELEASE "-O2" CACHE STRING "Release flags (no NDEBUG: see above)" FORCE)
set(CMAKE_C_FLAGS_RELEASE "-O2" CACHE STRING "Release flags (no NDEBUG: see above)" FORCE)
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g" CACHE STRING "RelWithDebInfo flags (no NDEBUG)" FORCE)
set(CMAKE_C_FLAGS_RELWITHDEBINFO "-O2 -g" CACHE STRING "RelWithDebInfo flags (no NDEBUG)" FORCE)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(SLUNG_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(SLUNG_SANITIZE)
  # -O1 is what ASan recommends, and -g1 keeps file:line in its reports: together
  # they halve the compile time of -O2 -g, the longest stage of CI.
  set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O1 -g1" CACHE STRING "Sanitized flags (no NDEBUG)" FORCE)
  set(CMAKE_C_FLAGS_RELWITHDEBINFO "-O1 -g1" CACHE STRING "Sanitized flags (no NDEBUG)" FORCE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Simbody REQUIRED)
# Opt-in (scripts/build-ndebug-simbody): a Simbody built with NDEBUG, so the
# rule above turns round: every file is compiled with NDEBUG to match its
# StateImpl.h layout. Never against Debian's package, which has the checks on.
option(SLUNG_SIMBODY_NDEBUG "Link a Simbody built with NDEBUG and compile Slung with NDEBUG" OFF)
if(SLUNG_SIMBODY_NDEBUG)
  if(Simbody_DIR MATCHES "^/usr/")
    message(FATAL_ERROR "SLUNG_SIMBODY_NDEBUG=ON but Simbody_DIR = ${Simbody_DIR} is Debian's "
                        "package (built without NDEBUG): pass -DSimbody_DIR=<prefix>/lib/cmake/simbody "
                        "of the build of scripts/build-ndebug-simbody, or drop the option")
  endif()
  add_compile_definitions(NDEBUG)
endif()
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(CLI11 CONFIG REQUIRED)
find_package(tomlplusplus QUIET)
find_package(GTest REQUIRED)
find_package(benchmark QUIET)
find_package(Threads REQUIRED)

# Git revision recorded in every HDF5 file.
execute_process(COMMAND git rev-parse HEAD WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE SLUNG_GIT_SHA OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
execute_process(COMMAND git status --porcelain --untracked-files=no WORKING_DIRECTORY ${CMAKE_SOURCE_DIR}
                OUTPUT_VARIABLE SLUNG_GIT_STATUS OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT SLUNG_GIT_SHA)
  set(SLUNG_GIT_SHA "unknown")
endif()
if(SLUNG_GIT_STATUS)
  set(SLUNG_GIT_DIRTY 1)
else()
  set(SLUNG_GIT_DIRTY 0)
endif()

enable_testing()
include(GoogleTest)

add_subdirectory(src/math)
add_subdirectory(src/sundials)
add_subdirectory(src)
add_subdirectory(plant)
add_subdirectory(control)
add_subdirectory(estimation)
add_subdirectory(experiments)
add_subdirectory(bindings)
add_subdirectory(tests)

include(cmake/SlungInstall.cmake)
include(cmake/SlungDoxygen.cmake)
