# np_atlas: the one small library both bake and player link. The atlas format (reader, writer,
# validation) and the contract plumbing both CLIs need: diagnostics, exit codes, strict YAML,
# progress output, interrupts, staged (atomic) outputs.
add_library(np_atlas
  bounded_file.cpp
  diagnostics.cpp
  interrupt.cpp
  json_reader.cpp
  manifest_io.cpp
  progress.cpp
  set_manifest.cpp
  staged_path.cpp
  yaml_strict.cpp
)
target_include_directories(np_atlas PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(np_atlas
  PUBLIC yaml-cpp nlohmann_json::nlohmann_json
  PRIVATE np_warnings)

# np_atlas_images: the OpenCV side both programs share (OpenCV stays out of np_atlas): decodes
# atlas pages into plain buffers, writes PNG files (png_file.hpp), and picks the codec a video is
# written with (video_writer.hpp).
add_library(np_atlas_images
  manifest_images.cpp
  png_file.cpp
  video_writer.cpp
)
target_link_libraries(np_atlas_images
  PUBLIC np_atlas
  PRIVATE opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio np_warnings)
