# A minimal consumer of an installed Slung, configured (not built) by
# consumer_test.sh to check what find_package(Slung) accepts and refuses.
cmake_minimum_required(VERSION 3.22)
project(slung_consumer_probe LANGUAGES CXX)

set(PROBE_CASE "ok" CACHE STRING "ok | release_default | directory_definition | target_definition | sundials")
set(PROBE_REQUEST "0.3" CACHE STRING "version passed to find_package(Slung)")

if(NOT PROBE_CASE STREQUAL "release_default")
  set(CMAKE_CXX_FLAGS_RELEASE "-O2")
endif()
if(PROBE_CASE STREQUAL "sundials")
  add_library(SUNDIALS::cvode INTERFACE IMPORTED)
endif()

find_package(Slung ${PROBE_REQUEST} REQUIRED)
message(STATUS "probe: found Slung ${Slung_VERSION}")

add_executable(probe probe.cc)
target_link_libraries(probe PRIVATE Slung::experiments)
# Both come after find_package(Slung): the end-of-configure check sees them.
if(PROBE_CASE STREQUAL "directory_definition")
  add_compile_definitions(NDEBUG)
elseif(PROBE_CASE STREQUAL "target_definition")
  target_compile_definitions(probe PRIVATE NDEBUG)
endif()
