# libFuzzer harnesses (NP_FUZZ, the fuzz preset; scripts/fuzz runs them). Each links only the
# libraries of the reader it feeds, so the fuzz build stays a few minutes on two cores.
add_custom_target(np_fuzz)

function(np_add_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARGN} np_warnings)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(np_fuzz ${name})
endfunction()

np_add_fuzzer(scene_fuzz np_scene np_sim)
np_add_fuzzer(app_config_fuzz np_player_config)
np_add_fuzzer(atlas_manifest_fuzz np_atlas)
np_add_fuzzer(set_manifest_fuzz np_atlas)
np_add_fuzzer(trace_fuzz np_player_input_mapping)
np_add_fuzzer(clip_layout_fuzz np_clip hdf5::hdf5)
# The set file's reader alone: np_set as a whole would pull in np_render and OpenCV.
np_add_fuzzer(set_file_fuzz np_scene np_sim)
target_sources(set_file_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/bake/set/set_file.cpp
                                     ${PROJECT_SOURCE_DIR}/bake/set/sweep.cpp
                                     ${PROJECT_SOURCE_DIR}/bake/set/sweep_scene.cpp)
