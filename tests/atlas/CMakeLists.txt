np_add_test(np_atlas_tests
  SOURCES
    diagnostics_test.cpp
    manifest_io_test.cpp
    progress_test.cpp
    set_manifest_test.cpp
    staged_path_test.cpp
    yaml_strict_test.cpp
  LIBS np_atlas)

np_add_test(np_atlas_images_tests
  SOURCES manifest_images_test.cpp video_writer_test.cpp
  LIBS np_atlas_images opencv_core opencv_imgcodecs opencv_videoio)
