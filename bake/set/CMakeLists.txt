# np_set: clip sets (docs/set-format.md). The set file (strict YAML naming scenes, render options
# and motion descriptors) and `bake set`'s orchestration: which clips are complete, baking the
# rest in parallel through the simulate function bake/cli passes in and np_render, then the
# cross-clip transitions (bake/render/set_transitions) and set.json (atlas/set_manifest); the
# plan and records behind `bake set --status`, and the Slurm submission (docs/batch.md).
add_library(np_set
  set_bake.cpp
  set_file.cpp
  set_plan.cpp
  set_state.cpp
  set_status.cpp
  run_capture.cpp
  slurm.cpp
  sweep.cpp
  sweep_scene.cpp
)
target_include_directories(np_set PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(np_set
  PUBLIC np_atlas np_scene np_render
  PRIVATE np_clip Threads::Threads np_warnings)
