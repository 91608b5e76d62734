// Fuzzes set.json as read_set_manifest reads it: parse_json -> set_from_json (which validates)
// -> validate_set_manifest.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "atlas/json_reader.hpp"
#include "atlas/set_manifest.hpp"
#include "tests/fuzz/fuzz_check.hpp"

namespace {

constexpr const char* kFile = "fuzz/set/set.json";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  np::Diagnostics diag;
  const std::optional<nlohmann::json> j = np::atlas::parse_json(text, kFile, "rebake the set", diag);
  if (!j) {
    np::fuzz::check_failed(diag, kFile);
    return 0;
  }
  const np::atlas::SetManifest m = np::atlas::set_from_json(*j, kFile, diag);
  if (diag.empty()) {
    np::atlas::validate_set_manifest(m, kFile, diag);
    if (!diag.empty()) {
      np::fuzz::broken("set_from_json accepted what validate_set_manifest rejects", format(diag.items().front()));
    }
  }
  np::fuzz::check_diagnostics(diag, kFile);
  return 0;
}
