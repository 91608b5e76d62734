np_add_test(np_render_tests
  SOURCES
    atlas_writer_test.cpp
    capsule_raster_test.cpp
    frame_renderer_test.cpp
    pile_occlusion_test.cpp
    preview_test.cpp
    set_transitions_test.cpp
    strand_shading_test.cpp
    transitions_test.cpp
  LIBS np_render np_atlas_images opencv_core opencv_imgcodecs opencv_videoio)
