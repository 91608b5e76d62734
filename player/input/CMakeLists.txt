# np_player_input: device backends and the pure mapping from raw samples to pan motion.
# The pure part (events, conversion, fusion, keyboard motion, mapping, traces) is its own
# library with no device includes, so tests and the benchmark link it without SDL or xwiimote.
add_library(np_player_input_mapping
  input_event.cpp
  imu_convert.cpp
  tilt_filter.cpp
  keyboard_motion.cpp
  input_mapper.cpp
  trace.cpp
  replay_source.cpp
)
target_include_directories(np_player_input_mapping PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(np_player_input_mapping PUBLIC Eigen3::Eigen np_atlas PRIVATE np_warnings)

add_library(np_player_input
  wiimote_source.cpp
  sdl_input.cpp
)
target_link_libraries(np_player_input
  PUBLIC np_player_input_mapping
  PRIVATE SDL2::SDL2 PkgConfig::XWIIMOTE np_warnings)
