np_add_test(np_scene_tests
  SOURCES
    scene_test.cpp
    source_map_test.cpp
    golden_hash_test.cpp
  LIBS np_scene np_sim)
