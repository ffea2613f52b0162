# slung_primitives: small reusable blocks (sources, gains, holds, sinks).
add_library(slung_primitives
  adder.cc
  band_limited_white_noise.cc
  constant_vector_source.cc
  gain.cc
  pulse.cc
  sine.cc
  vector_log.cc
  vector_log_sink.cc
  zero_order_hold.cc
)
target_include_directories(slung_primitives PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(slung_primitives PUBLIC slung_systems)
