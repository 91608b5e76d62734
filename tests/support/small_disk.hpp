#pragma once
/// \file small_disk.hpp
/// A tiny tmpfs to test what the programs do when the disk fills up. Mounting needs root (or
/// CAP_SYS_ADMIN); where mount(2) is not permitted `mounted()` is false and a test skips with a
/// Catch2 WARN rather than fail.

#include <sys/mount.h>

#include <cstddef>
#include <filesystem>
#include <string>

namespace np::test {

/// A tmpfs of `bytes` (rounded up to pages) mounted on `dir` (created), unmounted on destruction.
class SmallDisk {
 public:
  SmallDisk(std::filesystem::path dir, std::size_t bytes) : dir_(std::move(dir)) {
    std::filesystem::create_directories(dir_);
    const std::string options = "size=" + std::to_string(bytes);
    mounted_ = ::mount("tmpfs", dir_.c_str(), "tmpfs", 0, options.c_str()) == 0;
  }
  ~SmallDisk() {
    if (mounted_) ::umount2(dir_.c_str(), MNT_DETACH);
  }
  SmallDisk(const SmallDisk&) = delete;
  SmallDisk& operator=(const SmallDisk&) = delete;

  bool mounted() const { return mounted_; }
  const std::filesystem::path& path() const { return dir_; }
  /// `path() / name`.
  std::filesystem::path operator/(const std::string& name) const { return dir_ / name; }
  /// Names in the mounted directory (what a failed run left behind).
  int entries() const {
    int n = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir_)) ++n;
    return n;
  }

 private:
  std::filesystem::path dir_;
  bool mounted_ = false;
};

}  // namespace np::test
