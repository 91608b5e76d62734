np_add_test(np_clip_tests
  SOURCES
    clip_io_test.cpp
  LIBS np_clip hdf5::hdf5)
