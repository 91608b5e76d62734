#include "atlas/staged_path.hpp"

#include <unistd.h>

#include <system_error>

#include "atlas/diagnostics.hpp"

namespace fs = std::filesystem;

namespace np {

fs::path StagedPath::staging_path_for(const fs::path& final_path, const std::string& suffix) {
  // Built by appending (not `"." + name + suffix`), which also dodges a GCC 12 -O3 -Wrestrict
  // false positive in operator+.
  std::string name = ".";
  name += final_path.filename().string();
  name += suffix;
  return final_path.parent_path() / name;
}

StagedPath::StagedPath(fs::path final_path, const std::string& suffix)
    : final_(std::move(final_path)), temp_(staging_path_for(final_, suffix)) {}

StagedPath::~StagedPath() {
  if (!committed_ && !keep_) discard();
}

void StagedPath::discard() {
  std::error_code ec;
  fs::remove_all(temp_, ec);
}

void StagedPath::commit() {
  std::error_code ec;
  if (fs::is_directory(temp_) && fs::exists(final_)) {
    // rename(2) cannot replace a non-empty directory: move the old one aside first.
    const fs::path old = staging_path_for(final_, ".old");
    fs::remove_all(old, ec);
    fs::rename(final_, old, ec);
    if (ec) fail_io(final_.string(), "cannot replace the existing output: " + ec.message(), "remove it or choose another output path");
    fs::rename(temp_, final_, ec);
    if (ec) {
      std::error_code ignore;
      fs::rename(old, final_, ignore);
      fail_io(final_.string(), "cannot move the finished output into place: " + ec.message(), "check permissions and free space");
    }
    fs::remove_all(old, ec);
  } else {
    fs::rename(temp_, final_, ec);
    if (ec) fail_io(final_.string(), "cannot move the finished output into place: " + ec.message(), "check permissions and free space");
  }
  committed_ = true;
}

void require_writable_parent(const fs::path& path) {
  fs::path parent = path.parent_path();
  if (parent.empty()) parent = ".";
  std::error_code ec;
  if (!fs::is_directory(parent, ec)) {
    fail_io(path.string(), "the output directory '" + parent.string() + "' does not exist", "create it first or choose another output path");
  }
  if (access(parent.c_str(), W_OK) != 0) {
    fail_io(path.string(), "the output directory '" + parent.string() + "' is not writable", "check its permissions or choose another output path");
  }
}

}  // namespace np
