// Fuzzes the player's --config path: strict YAML -> read_app_config + read_model_config, as
// load_player_config reads a kiosk file. Bad files end as diagnostics; anything thrown is a finding.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "atlas/yaml_strict.hpp"
#include "player/config/app_config.hpp"
#include "player/config/model_config.hpp"
#include "tests/fuzz/fuzz_check.hpp"

namespace {

constexpr const char* kFile = "fuzz/kiosk.yaml";

void read_config(const np::yaml::Document& doc, np::Diagnostics& diag) {
  np::config::read_app_config(doc, diag);
  np::yaml::MapReader root(doc.root, doc.file, "", diag);
  np::yaml::MapReader model = root.map("model");
  np::config::read_model_config(model);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  np::Diagnostics diag;
  const std::optional<np::yaml::Document> doc = np::yaml::load_string(text, kFile, diag);
  if (!doc) {
    np::fuzz::check_failed(diag, kFile);
    return 0;
  }
  read_config(*doc, diag);
  np::fuzz::check_diagnostics(diag, kFile);
  return 0;
}
