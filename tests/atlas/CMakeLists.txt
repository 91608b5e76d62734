np_add_test(np_atlas_tests
  SOURCES
    diagnostics_test.cpp
    progress_test.cpp
    staged_path_test.cpp
    yaml_strict_test.cpp
  LIBS np_atlas)
