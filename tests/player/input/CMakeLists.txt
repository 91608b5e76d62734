np_add_test(np_player_input_tests
  SOURCES
    imu_mapping_test.cpp
    keyboard_motion_test.cpp
    stick_mapping_test.cpp
    trace_test.cpp
  LIBS np_player_input_mapping)
