# The `player` executable (CLI11) and np_player_app, the session/loop library the tests and the
# frame benchmark link.

add_library(np_player_app
  clip_log.cpp
  clip_set_loader.cpp
  data_paths.cpp
  frame_driver.cpp
  frame_output.cpp
  health.cpp
  player_session.cpp
  service_notify.cpp
  session_setup.cpp
  stage_timer.cpp
)
target_include_directories(np_player_app PUBLIC ${PROJECT_SOURCE_DIR})
# The source tree's data is a fallback for programs run from this build tree only, so an
# installed player never reads the tree it was built from.
target_compile_definitions(np_player_app PRIVATE NP_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
                                                 NP_BUILD_TREE_DIR="${PROJECT_BINARY_DIR}")
target_link_libraries(np_player_app
  PUBLIC np_player_config np_player_input np_player_view np_player_model np_atlas_images
  PRIVATE SDL2::SDL2 PkgConfig::SYSTEMD opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio np_warnings)

add_executable(player main.cpp)
target_link_libraries(player PRIVATE np_player_app CLI11::CLI11 np_warnings)
