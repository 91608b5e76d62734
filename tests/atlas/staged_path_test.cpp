#include <catch2/catch.hpp>

#include <fstream>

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
