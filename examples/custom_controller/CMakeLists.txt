# An out-of-tree program built on an installed Slung:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=/path/to/slung/prefix
#   cmake --build build -j2
cmake_minimum_required(VERSION 3.22)
project(slung_custom_controller LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Slung refuses NDEBUG (its package config explains why): optimize without it.
set(CMAKE_CXX_FLAGS_RELEASE "-O2")
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g")

find_package(Slung 0.3 REQUIRED)

add_executable(custom_slung main.cc pd_lift_controller.cc)
target_link_libraries(custom_slung PRIVATE Slung::experiments)
