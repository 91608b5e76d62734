np_add_test(np_player_view_tests
  SOURCES
    camera_test.cpp
    food_fields_test.cpp
    look_test.cpp
    render_test.cpp
  LIBS np_player_view np_player_test_fixtures np_look_metrics)

# Pixel measures of mask-mode frames, shared by the view tests and bench_look.
add_library(np_look_metrics STATIC look_metrics.cpp)
target_include_directories(np_look_metrics PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(np_look_metrics PRIVATE opencv_core opencv_imgproc np_warnings)
