# np_player_model: the pure solid-group heightfield model (SPEC B) and noodle clock (SPEC C2-C4).
# Links Eigen only: a stray GL/device/I/O include fails to build.
add_library(np_player_model
  grid.cpp
  force.cpp
  surface_cylinder.cpp
  surface_ellipsoid.cpp
  spatula.cpp
  collapse.cpp
  spill.cpp
  texture_sliding.cpp
  noodle_clock.cpp
  motion_recognizer.cpp
  clip_set.cpp
  clip_switch.cpp
  step.cpp
)
target_include_directories(np_player_model PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(np_player_model PUBLIC Eigen3::Eigen PRIVATE np_warnings)
