# The `bake` executable: one file per subcommand (cmd_*.cpp), main.cpp dispatches.
add_executable(bake
  main.cpp
  cmd_info.cpp
  cmd_render.cpp
  cmd_run.cpp
  cmd_set.cpp
  cmd_simulate.cpp
  cmd_validate.cpp
  info_set.cpp
)
target_include_directories(bake PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bake PRIVATE np_atlas CLI11::CLI11 np_warnings)
# bake simulate / validate (bake-io)
target_link_libraries(bake PRIVATE np_scene np_clip np_sim)
# bake render / info / run (render)
target_link_libraries(bake PRIVATE np_render)
# bake set (clip sets)
target_link_libraries(bake PRIVATE np_set)
