// Fuzzes the scene path of `bake validate`: strict YAML (atlas/yaml_strict) -> parse_scene ->
// validate_scene. Every bad file must end as diagnostics naming it; anything thrown is a finding.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "bake/scene/scene.hpp"
#include "tests/fuzz/fuzz_check.hpp"

namespace {

constexpr const char* kFile = "fuzz/scene.yaml";

void check_scene(const np::bake::Scene& s) {
  // A scene that loads is one `bake simulate` runs: its frame count must be a sane integer.
  if (s.frame_count() < 1) np::fuzz::broken("accepted scene records no frame", s.model.name);
  if (s.file != kFile) np::fuzz::broken("scene names another file", s.file);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  np::Diagnostics diag;
  const std::optional<np::bake::Scene> scene = np::bake::load_scene_text(text, kFile, diag);
  if (scene) {
    np::fuzz::check_diagnostics(diag, kFile);
    check_scene(*scene);
  } else {
    np::fuzz::check_failed(diag, kFile);
  }
  return 0;
}
