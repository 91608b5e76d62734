# np_player_view: the OpenGL 3.3 core renderer (libepoxy), drawing into an SDL2 window or a
# headless EGL framebuffer. The mesh builder and camera are plain C++ (no GL) and unit-tested.
add_library(np_player_view
  atlas_texture.cpp
  camera.cpp
  egl_context.cpp
  gl_context.cpp
  food_fields.cpp
  renderer.cpp
  sdl_window_context.cpp
  shader_program.cpp
  shaders.cpp
)
target_include_directories(np_player_view PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(np_player_view
  PUBLIC np_player_model np_atlas_images Eigen3::Eigen
  PRIVATE PkgConfig::EPOXY SDL2::SDL2 opencv_core opencv_imgproc np_warnings)
