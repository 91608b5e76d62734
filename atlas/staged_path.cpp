#include "atlas/staged_path.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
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

bool sync_to_disk(const fs::path& path, std::string& error) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    error = std::strerror(errno);
    return false;
  }
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  // A file system that cannot sync (EINVAL, EROFS: a read-only or special one) has nothing
  // more to make durable.
  if (rc != 0 && err != EINVAL && err != EROFS && err != ENOTSUP) {
    error = std::strerror(err);
    return false;
  }
  return true;
}

namespace {

// Makes a staged output durable before it is renamed into place: every file of it, then every
// directory (their entries), so that a power cut after the rename never leaves a finished name
// over missing data.
void sync_tree(const fs::path& path, const fs::path& final_path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    for (const fs::directory_entry& e : fs::directory_iterator(path, ec)) sync_tree(e.path(), final_path);
  } else if (!fs::is_regular_file(path, ec)) {
    return;
  }
  std::string error;
  if (!sync_to_disk(path, error)) {
    fail_io(final_path.string(), "cannot flush the output to disk: " + error, "check the disk and its free space, then run again");
  }
}

}  // namespace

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
  sync_tree(temp_, final_);
  commit_rename();
  // The rename itself is durable once the directory holding both names is.
  fs::path parent = final_.parent_path();
  if (parent.empty()) parent = ".";
  std::string error;
  if (!sync_to_disk(parent, error)) {
    fail_io(final_.string(), "cannot flush the output's directory to disk: " + error, "check the disk, then run again");
  }
}

void StagedPath::commit_rename() {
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

void write_text_file(const fs::path& path, const std::string& text, const std::string& what) {
  StagedPath staged(path);
  {
    std::ofstream out(staged.temp(), std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) fail_io(path.string(), "cannot write " + what, "check free space and permissions");
  }
  staged.commit();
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
