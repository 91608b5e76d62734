#pragma once
/// \file temp_dir.hpp
/// A fresh temporary directory per test, removed when the test ends.

#include <filesystem>
#include <string>

namespace np::test {

/// Creates `$TMPDIR/noodlepan-<tag>-XXXXXX` and removes it (recursively) on destruction.
class TempDir {
 public:
  explicit TempDir(const std::string& tag = "test");
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  /// `path() / name`.
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }
  /// Writes `text` to `path() / name` and returns the full path.
  std::filesystem::path write(const std::string& name, const std::string& text) const;

 private:
  std::filesystem::path path_;
};

/// The source tree's root (configs/, data/ live there).
std::filesystem::path source_dir();
/// The build tree's root (bake/cli/bake, player/app/player live there).
std::filesystem::path binary_dir();

}  // namespace np::test
