# np_render: the OpenCV renderer of clip frames (capsule ray-casting, shading, supersampling),
# the transition table, the atlas writer and the preview (video + contact sheet).
# OpenSSL's libcrypto (found at the top level) gives the SHA-256 the manifest records for its source clip.
add_library(np_render
  atlas_writer.cpp
  capsule_raster.cpp
  frame_renderer.cpp
  pile_occlusion.cpp
  preview.cpp
  render_job.cpp
  set_transitions.cpp
  sha256.cpp
  strand_shading.cpp
  transitions.cpp
)
target_include_directories(np_render PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(np_render
  PUBLIC np_atlas np_atlas_images np_scene np_clip opencv_core Threads::Threads
  PRIVATE opencv_imgproc opencv_imgcodecs opencv_videoio OpenSSL::Crypto Eigen3::Eigen np_warnings)
