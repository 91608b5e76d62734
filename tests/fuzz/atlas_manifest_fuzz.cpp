// Fuzzes atlas.json as read_manifest reads it: parse_json -> from_json (which validates) ->
// validate. Page files are not opened (validate_files touches the disk, not the text).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "atlas/json_reader.hpp"
#include "atlas/manifest_io.hpp"
#include "tests/fuzz/fuzz_check.hpp"

namespace {

constexpr const char* kFile = "fuzz/atlas/atlas.json";

void check_accepted(const np::atlas::Manifest& m) {
  // What the player does with a valid manifest: locate every frame inside its page.
  for (int f = 0; f < m.frame_count; ++f) {
    const np::atlas::FrameRect r = np::atlas::frame_rect(m, f);
    const np::atlas::PageSize p = np::atlas::page_size(m, m.pages.at(static_cast<std::size_t>(r.page)));
    if (r.x_px < 0 || r.y_px < 0 || r.x_px + r.width_px > p.width_px || r.y_px + r.height_px > p.height_px) {
      np::fuzz::broken("frame lies outside its page", std::to_string(f));
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  np::Diagnostics diag;
  const std::optional<nlohmann::json> j = np::atlas::parse_json(text, kFile, "rebake the atlas", diag);
  if (!j) {
    np::fuzz::check_failed(diag, kFile);
    return 0;
  }
  const np::atlas::Manifest m = np::atlas::from_json(*j, kFile, diag);
  if (diag.empty()) {
    np::atlas::validate(m, kFile, diag);
    if (!diag.empty()) np::fuzz::broken("from_json accepted what validate rejects", format(diag.items().front()));
    check_accepted(m);
  }
  np::fuzz::check_diagnostics(diag, kFile);
  return 0;
}
