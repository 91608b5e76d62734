np_add_test(np_player_model_tests
  SOURCES
    grid_test.cpp
    force_test.cpp
    surface_test.cpp
    spatula_test.cpp
    collapse_test.cpp
    spill_test.cpp
    texture_sliding_test.cpp
    noodle_clock_test.cpp
    clip_switch_test.cpp
    motion_recognizer_test.cpp
    step_test.cpp
  LIBS np_player_model)
