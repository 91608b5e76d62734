# np_atlas: the one small library both bake and player link. The atlas format (reader, writer,
# validation) and the contract plumbing both CLIs need: diagnostics, exit codes, strict YAML,
# progress output, interrupts, staged (atomic) outputs.
add_library(np_atlas
  diagnostics.cpp
  interrupt.cpp
  progress.cpp
  staged_path.cpp
  yaml_strict.cpp
)
target_include_directories(np_atlas PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(np_atlas
  PUBLIC yaml-cpp nlohmann_json::nlohmann_json
  PRIVATE np_warnings)
