# np_scene: YAML scene -> specs the simulator and renderer compile from (strict loading).
add_library(np_scene
  render_settings.cpp
  scene_parse.cpp
  scene_validate.cpp
  source_map.cpp
)
target_include_directories(np_scene PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(np_scene PUBLIC np_atlas PRIVATE np_sim np_warnings)
