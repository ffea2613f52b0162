# slung_estimation: UDE disturbance estimator (Eq. 16-17) and the true effective disturbances (Eq. 7).
add_library(slung_estimation
  ude_estimator_law.cc
  ude_estimator.cc
  disturbance_truth.cc
)
target_include_directories(slung_estimation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(slung_estimation PUBLIC slung_math slung_systems slung_plant Eigen3::Eigen)
