# Player app tests, plus the tiny-atlas fixture the player view, app and e2e tests share.
add_library(np_player_test_fixtures STATIC tiny_atlas.cpp)
target_include_directories(np_player_test_fixtures PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(np_player_test_fixtures PUBLIC np_atlas PRIVATE opencv_core opencv_imgproc opencv_imgcodecs np_warnings)

add_executable(np_make_tiny_atlas make_tiny_atlas.cpp)
target_link_libraries(np_make_tiny_atlas PRIVATE np_player_test_fixtures np_warnings)

np_add_test(np_player_app_tests
  SOURCES
    app_config_test.cpp
    frame_driver_test.cpp
    frame_output_test.cpp
    health_test.cpp
    motion_choice_test.cpp
  LIBS np_player_app np_player_config opencv_core opencv_videoio)
