// Fuzzes `bake set`'s set file (strict YAML, docs/set-format.md) up to the point where scenes
// would be opened: parse_set_text. Bad files end as diagnostics naming the set file.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "bake/set/set_file.hpp"
#include "tests/fuzz/fuzz_check.hpp"

namespace {

constexpr const char* kFile = "fuzz/sets/set.yaml";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  np::Diagnostics diag;
  const std::optional<np::bake::SetFile> set = np::bake::parse_set_text(text, kFile, diag);
  if (set) {
    np::fuzz::check_diagnostics(diag, kFile);
  } else {
    np::fuzz::check_failed(diag, kFile);
  }
  return 0;
}
