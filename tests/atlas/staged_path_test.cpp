#include <catch2/catch.hpp>

#include <fstream>
#include <string>

#include "atlas/diagnostics.hpp"
#include "atlas/staged_path.hpp"
#include "tests/support/temp_dir.hpp"

namespace fs = std::filesystem;

TEST_CASE("an uncommitted staged file leaves nothing behind", "[staged]") {
  np::test::TempDir dir;
  const fs::path final_path = dir / "clip.h5";
  {
    np::StagedPath staged(final_path);
    std::ofstream(staged.temp()) << "half";
    CHECK(fs::exists(staged.temp()));
  }
  CHECK_FALSE(fs::exists(final_path));
  CHECK_FALSE(fs::exists(np::StagedPath::staging_path_for(final_path)));
}

TEST_CASE("a kept staged file survives for resume", "[staged]") {
  np::test::TempDir dir;
  const fs::path final_path = dir / "clip.h5";
  {
    np::StagedPath staged(final_path);
    std::ofstream(staged.temp()) << "half";
    staged.keep();
  }
  CHECK_FALSE(fs::exists(final_path));
  CHECK(fs::exists(np::StagedPath::staging_path_for(final_path)));
}

TEST_CASE("committing a directory replaces the old one whole", "[staged]") {
  np::test::TempDir dir;
  const fs::path final_path = dir / "atlas";
  fs::create_directories(final_path);
  std::ofstream(final_path / "stale.png") << "old";
  {
    np::StagedPath staged(final_path);
    fs::create_directories(staged.temp());
    std::ofstream(staged.temp() / "atlas.json") << "{}";
    staged.commit();
  }
  CHECK(fs::exists(final_path / "atlas.json"));
  CHECK_FALSE(fs::exists(final_path / "stale.png"));
  CHECK_FALSE(fs::exists(np::StagedPath::staging_path_for(final_path, ".old")));
}

TEST_CASE("an output directory that does not exist is an I/O error", "[staged]") {
  np::test::TempDir dir;
  try {
    np::require_writable_parent(dir / "missing" / "clip.h5");
    FAIL("no error");
  } catch (const np::UserError& e) {
    CHECK(e.code() == np::ExitCode::kIo);
    CHECK(std::string(e.what()).find("does not exist") != std::string::npos);
  }
}

TEST_CASE("sync_to_disk flushes files and directories and names a missing path", "[staged]") {
  np::test::TempDir dir;
  const fs::path file = dir / "frame.png";
  std::ofstream(file) << "pixels";
  std::string error;
  CHECK(np::sync_to_disk(file, error));
  CHECK(np::sync_to_disk(dir.path(), error));
  CHECK(error.empty());
  CHECK_FALSE(np::sync_to_disk(dir / "missing", error));
  CHECK(error == "No such file or directory");
}

TEST_CASE("a committed nested directory arrives whole", "[staged]") {
  // commit() syncs every file and directory of the staged tree before the rename: a tree with a
  // subdirectory must still commit whole (whether the data reached the platter is not seen here).
  np::test::TempDir dir;
  const fs::path final_path = dir / "atlas";
  {
    np::StagedPath staged(final_path);
    fs::create_directories(staged.temp() / "frames");
    std::ofstream(staged.temp() / "atlas.json") << "{}";
    std::ofstream(staged.temp() / "frames" / "0.png") << "p";
    staged.commit();
  }
  CHECK(fs::file_size(final_path / "atlas.json") == 2);
  CHECK(fs::file_size(final_path / "frames" / "0.png") == 1);
  CHECK_FALSE(fs::exists(np::StagedPath::staging_path_for(final_path)));
}
