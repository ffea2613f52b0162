# slung_math: the bottom layer. SO(3) helpers, Euler angles and the number
# formatter. Depends on Eigen only; every other Slung library may link it, and
# it links none of them.
add_library(slung_math
  so3.cc
)
target_include_directories(slung_math PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(slung_math PUBLIC Eigen3::Eigen)
