#include "player/app/data_paths.hpp"

#include <unistd.h>

#include <cstdlib>

#ifndef NP_SOURCE_DATA_DIR
#define NP_SOURCE_DATA_DIR ""
#endif
#ifndef NP_BUILD_TREE_DIR
#define NP_BUILD_TREE_DIR ""
#endif

namespace np::app {
namespace {

std::filesystem::path executable_dir() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path() : exe.parent_path();
}

/// True when `exe_dir` lies inside the build tree this program was compiled in.
bool in_build_tree(const std::filesystem::path& exe_dir) {
  if (*NP_BUILD_TREE_DIR == '\0' || exe_dir.empty()) return false;
  std::error_code ec;
  const auto tree = std::filesystem::weakly_canonical(NP_BUILD_TREE_DIR, ec);
  if (ec) return false;
  const auto rel = std::filesystem::weakly_canonical(exe_dir, ec).lexically_relative(tree);
  return !ec && !rel.empty() && *rel.begin() != "..";
}

}  // namespace

std::vector<std::filesystem::path> data_dir_candidates() {
  std::vector<std::filesystem::path> out;
  if (const char* env = std::getenv("NP_DATA_DIR"); env != nullptr && *env != '\0') out.emplace_back(env);
  const auto exe = executable_dir();
  if (!exe.empty()) out.push_back(exe.parent_path() / "share" / "noodlepan");
  if (*NP_SOURCE_DATA_DIR != '\0' && in_build_tree(exe)) out.emplace_back(NP_SOURCE_DATA_DIR);
  return out;
}

std::filesystem::path data_dir() {
  const auto c = data_dir_candidates();
  for (const auto& p : c) {
    std::error_code ec;
    if (std::filesystem::is_directory(p, ec)) return p;
  }
  return c.empty() ? std::filesystem::path("data") : c.front();
}

std::filesystem::path default_atlas_dir() { return data_dir() / "atlas"; }

std::filesystem::path default_set_dir() {
  std::error_code ec;
  const std::filesystem::path set = data_dir() / "set";
  return std::filesystem::is_regular_file(set / "set.json", ec) ? set : default_atlas_dir();
}

}  // namespace np::app
