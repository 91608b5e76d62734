np_add_test(np_player_config_tests
  SOURCES
    model_config_test.cpp
  LIBS np_player_config)
