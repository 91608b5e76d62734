#pragma once
/// \file staged_path.hpp
/// Writes a file or directory under a temporary sibling name and renames it into place only when
/// it is complete, so a crash, a full disk or Ctrl-C never leaves an output that looks finished.

#include <filesystem>
#include <string>

namespace np {

/// A staging path next to `final_path`: `<dir>/.<name><suffix>`. Write everything to `temp()`,
/// then `commit()`. If the object is destroyed uncommitted the staging path is removed, unless
/// `keep()` was called (a bake keeps its partial file so `--resume` can continue it).
/// fsync(2) of the file or directory at `path`; false with `error` set when it cannot be
/// opened or the sync fails (a file system that cannot sync at all counts as done).
bool sync_to_disk(const std::filesystem::path& path, std::string& error);

class StagedPath {
 public:
  explicit StagedPath(std::filesystem::path final_path, const std::string& suffix = ".partial");
  ~StagedPath();
  StagedPath(const StagedPath&) = delete;
  StagedPath& operator=(const StagedPath&) = delete;

  const std::filesystem::path& temp() const { return temp_; }
  const std::filesystem::path& final_path() const { return final_; }

  /// Flushes the staging path to disk (fsync of every file and directory in it), renames it
  /// onto the final path, replacing what was there (a directory is replaced whole), and flushes
  /// the parent directory. Throws `UserError` (exit 3) if a flush or the rename fails.
  void commit();
  /// Leaves the staging path on disk when destroyed uncommitted.
  void keep() { keep_ = true; }
  /// Removes the staging path now (ignoring errors).
  void discard();

  /// The staging path `StagedPath(final_path, suffix)` would use.
  static std::filesystem::path staging_path_for(const std::filesystem::path& final_path,
                                                const std::string& suffix = ".partial");

 private:
  void commit_rename();

  std::filesystem::path final_;
  std::filesystem::path temp_;
  bool committed_ = false;
  bool keep_ = false;
};

/// Writes `text` to `path` through a StagedPath, so the file is whole or absent; a failed write
/// is exit 3 saying it could not write `what` ("the set manifest").
void write_text_file(const std::filesystem::path& path, const std::string& text, const std::string& what);

/// Checks that the directory that would hold `path` exists and is writable; throws `UserError`
/// (exit 3) naming the path and the fix otherwise. Call before hours of work, not after.
void require_writable_parent(const std::filesystem::path& path);

}  // namespace np
