# np_player_config: the player's YAML config. model_config.* (player-model) reads the `model:`
# section into food::ModelConfig; the app settings (player-app) live beside it.
add_library(np_player_config
  app_config.cpp
  model_config.cpp
)
target_include_directories(np_player_config PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(np_player_config PUBLIC np_atlas np_player_model np_player_input_mapping PRIVATE np_warnings)
