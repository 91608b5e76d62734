#include <catch2/catch.hpp>

#include <fstream>

#include "atlas/diagnostics.hpp"
#include "atlas/manifest_io.hpp"
#include "tests/support/temp_dir.hpp"

namespace fs = std::filesystem;
using np::atlas::Manifest;

namespace {

/// 10 frames of 64 px on two pages of 2 x 3 (the second one partly filled).
Manifest sample_manifest() {
  Manifest m;
  m.frame_width_px = 64;
  m.frame_height_px = 64;
  m.extent_m = 0.325;
  m.height_scale_m = 1e-6;
  m.fps = 28.0;
  m.frame_count = 10;
  m.pages = {{"color-000.png", "normal-000.png", "height-000.png", 0, 2, 3},
             {"color-001.png", "normal-001.png", "height-001.png", 6, 2, 2}};
  for (int f = 0; f < 10; ++f) m.centroid_uv.push_back({0.5 + 0.01 * f, 0.5 - 0.02 * f});
  m.transitions = {{1, 7, 0.25}, {7, 1, 0.25}, {3, 9, 0.125}};
  m.source_clip = "clip.h5";
  m.source_sha256 = std::string(64, 'a');
  return m;
}

void touch_pages(const Manifest& m, const fs::path& dir) {
  for (const auto& p : m.pages) {
    for (const auto& name : {p.color, p.normal, p.height}) std::ofstream(dir / name) << "x";
  }
}

std::vector<np::Diagnostic> problems(const Manifest& m) {
  np::Diagnostics diag;
  np::atlas::validate(m, "atlas.json", diag);
  return diag.items();
}

bool mentions(const std::vector<np::Diagnostic>& d, const std::string& key) {
  for (const auto& x : d) {
    if (x.key.find(key) != std::string::npos) return true;
  }
  return false;
}

}  // namespace

TEST_CASE("a manifest round-trips through atlas.json", "[manifest]") {
  np::test::TempDir dir("manifest");
  const Manifest m = sample_manifest();
  touch_pages(m, dir.path());
  np::atlas::write_manifest(m, dir.path());
  const Manifest r = np::atlas::load_manifest(dir.path());
  CHECK(r.format == "noodlepan-atlas");
  CHECK(r.version == 1);
  CHECK(r.frame_width_px == 64);
  CHECK(r.frame_height_px == 64);
  CHECK(r.extent_m == m.extent_m);
  CHECK(r.height_scale_m == m.height_scale_m);
  CHECK(r.fps == 28.0);
  CHECK(r.frame_count == 10);
  REQUIRE(r.pages.size() == 2);
  CHECK(r.pages[1].color == "color-001.png");
  CHECK(r.pages[1].first_frame == 6);
  CHECK(r.pages[1].rows == 2);
  REQUIRE(r.centroid_uv.size() == 10);
  CHECK(r.centroid_uv[9][0] == m.centroid_uv[9][0]);  // doubles survive exactly
  CHECK(r.centroid_uv[9][1] == m.centroid_uv[9][1]);
  REQUIRE(r.transitions.size() == 3);
  CHECK(r.transitions[2].from == 3);
  CHECK(r.transitions[2].to == 9);
  CHECK(r.transitions[2].cost == 0.125);
  CHECK(r.source_sha256 == m.source_sha256);
  // atlas.json itself may be named instead of its directory.
  CHECK(np::atlas::load_manifest(dir / "atlas.json").frame_count == 10);
}

TEST_CASE("frame_rect finds each frame in its page", "[manifest]") {
  const Manifest m = sample_manifest();
  const auto r5 = np::atlas::frame_rect(m, 5);
  CHECK(r5.page == 0);
  CHECK(r5.x_px == 64);
  CHECK(r5.y_px == 128);
  const auto r9 = np::atlas::frame_rect(m, 9);
  CHECK(r9.page == 1);
  CHECK(r9.x_px == 64);
  CHECK(r9.y_px == 64);
  CHECK(np::atlas::page_size(m, m.pages[0]).height_px == 192);
}

TEST_CASE("a manifest with a missing page file is rejected", "[manifest]") {
  np::test::TempDir dir("manifest");
  const Manifest m = sample_manifest();
  touch_pages(m, dir.path());
  np::atlas::write_manifest(m, dir.path());
  fs::remove(dir / "normal-001.png");
  np::Diagnostics diag;
  CHECK_FALSE(np::atlas::read_manifest(dir.path(), diag).has_value());
  REQUIRE(diag.size() == 1);
  CHECK(diag.items()[0].key == "pages[1].normal");
  CHECK(diag.items()[0].message.find("missing") != std::string::npos);
  try {
    np::atlas::load_manifest(dir.path());
    FAIL("expected a UserError");
  } catch (const np::UserError& e) {
    CHECK(e.code() == np::ExitCode::kBadInput);
    CHECK(std::string(e.what()).find("atlas.json") != std::string::npos);
  }
}

TEST_CASE("page paths that leave the atlas directory are rejected", "[manifest]") {
  for (const std::string bad : {"../color-000.png", "/etc/passwd", "sub/color.png", "..", ""}) {
    Manifest m = sample_manifest();
    m.pages[0].color = bad;
    CHECK(mentions(problems(m), "pages[0].color"));
  }
  CHECK(np::atlas::is_safe_file_name("color-000.png"));
  CHECK_FALSE(np::atlas::is_safe_file_name("a\\b.png"));
}

TEST_CASE("frame counts that disagree with the pages are rejected", "[manifest]") {
  Manifest m = sample_manifest();
  m.frame_count = 11;  // capacity is 6 + 4 = 10
  CHECK(mentions(problems(m), "frame_count"));
  m.frame_count = 7;  // the last page's second row would be empty
  CHECK(mentions(problems(m), "frame_count"));
  m = sample_manifest();
  m.pages[1].first_frame = 5;
  CHECK(mentions(problems(m), "pages[1].first_frame"));
  m = sample_manifest();
  m.centroid_uv.pop_back();
  CHECK(mentions(problems(m), "centroid_uv"));
  m = sample_manifest();
  m.transitions.push_back({2, 10, 0.0});
  CHECK(mentions(problems(m), "loop.transitions[3]"));
  CHECK(problems(sample_manifest()).empty());
}

TEST_CASE("sizes beyond the page limit are rejected", "[manifest]") {
  Manifest m = sample_manifest();
  m.pages[0].cols = 65;  // 65 * 64 = 4160 px > 4096
  CHECK(mentions(problems(m), "pages[0]"));
  m = sample_manifest();
  m.frame_width_px = 5000;
  CHECK(mentions(problems(m), "frame"));
}

TEST_CASE("foreign and damaged manifests give one-line errors with places", "[manifest]") {
  np::test::TempDir dir("manifest");
  np::Diagnostics diag;
  CHECK_FALSE(np::atlas::read_manifest(dir.path(), diag).has_value());  // no atlas.json
  REQUIRE(diag.size() == 1);
  CHECK(diag.items()[0].file == (dir / "atlas.json").string());

  dir.write("atlas.json", "{\n  \"format\": \"noodlepan-atlas\",\n  \"version\": 1,\n  oops\n}\n");
  np::Diagnostics syntax;
  CHECK_FALSE(np::atlas::read_manifest(dir.path(), syntax).has_value());
  REQUIRE(syntax.size() == 1);
  CHECK(syntax.items()[0].line == 4);

  dir.write("atlas.json", R"({"format": "something-else", "version": 1})");
  np::Diagnostics foreign;
  CHECK_FALSE(np::atlas::read_manifest(dir.path(), foreign).has_value());
  CHECK(foreign.items()[0].key == "format");

  nlohmann::json j = np::atlas::to_json(sample_manifest());
  j["version"] = 2;
  np::Diagnostics version;
  np::atlas::from_json(j, "atlas.json", version);
  REQUIRE(version.size() == 1);
  CHECK(version.items()[0].key == "version");

  j = np::atlas::to_json(sample_manifest());
  j["pages"][0]["cols"] = "two";
  np::Diagnostics type;
  np::atlas::from_json(j, "atlas.json", type);
  REQUIRE(type.size() == 1);
  CHECK(type.items()[0].key == "pages[0].cols");
  CHECK(np::format(type.items()[0]).find('\n') == std::string::npos);
}

TEST_CASE("write_manifest refuses an invalid manifest", "[manifest]") {
  np::test::TempDir dir("manifest");
  Manifest m = sample_manifest();
  m.frame_count = 0;
  CHECK_THROWS_AS(np::atlas::write_manifest(m, dir.path()), np::UserError);
  CHECK_FALSE(fs::exists(dir / "atlas.json"));
}

TEST_CASE("atlas.json is read only when it is a regular file within the size cap", "[manifest][bounds]") {
  np::test::TempDir dir("manifest-bounds");
  // A directory, or a link to an endless device, is refused without reading a byte.
  fs::create_directory(dir / "atlas.json");
  np::Diagnostics not_file;
  CHECK_FALSE(np::atlas::read_manifest(dir.path(), not_file).has_value());
  REQUIRE(not_file.size() == 1);
  CHECK(not_file.items()[0].message.find("not a regular file") != std::string::npos);
  fs::remove(dir / "atlas.json");
  fs::create_symlink("/dev/zero", dir / "atlas.json");
  np::Diagnostics device;
  CHECK_FALSE(np::atlas::read_manifest(dir.path(), device).has_value());
  REQUIRE(device.size() == 1);
  CHECK(device.items()[0].message.find("not a regular file") != std::string::npos);
  fs::remove(dir / "atlas.json");
  // A sparse file one byte over the cap is refused by size, not parsed.
  std::ofstream(dir / "atlas.json") << "{";
  fs::resize_file(dir / "atlas.json", np::atlas::kMaxManifestBytes + 1);
  np::Diagnostics large;
  CHECK_FALSE(np::atlas::read_manifest(dir.path(), large).has_value());
  REQUIRE(large.size() == 1);
  CHECK(large.items()[0].message.find("larger than") != std::string::npos);
  CHECK(large.items()[0].file == (dir / "atlas.json").string());
}

TEST_CASE("a number out of double range names atlas.json and its key", "[manifest][bounds]") {
  np::test::TempDir dir("manifest-range");
  nlohmann::json j = np::atlas::to_json(sample_manifest());
  std::string text = j.dump();
  const std::string fps = "\"fps\":28.0";
  REQUIRE(text.find(fps) != std::string::npos);
  text.replace(text.find(fps), fps.size(), "\"fps\":1e400");
  dir.write("atlas.json", text);
  np::Diagnostics diag;
  CHECK_FALSE(np::atlas::read_manifest(dir.path(), diag).has_value());
  REQUIRE(diag.size() == 1);
  CHECK(diag.items()[0].file == (dir / "atlas.json").string());
  CHECK(diag.items()[0].key == "fps");
  CHECK(diag.items()[0].message.find("range of a double") != std::string::npos);
  // Nested keys are named with their path.
  text = j.dump();
  const std::string extent = "\"extent_m\":0.325";
  REQUIRE(text.find(extent) != std::string::npos);
  text.replace(text.find(extent), extent.size(), "\"extent_m\":-1e999");
  dir.write("atlas.json", text);
  np::Diagnostics nested;
  CHECK_FALSE(np::atlas::read_manifest(dir.path(), nested).has_value());
  REQUIRE(nested.size() == 1);
  CHECK(nested.items()[0].key == "frame.extent_m");
}

TEST_CASE("loop.transitions is bounded per frame", "[manifest][bounds]") {
  Manifest m = sample_manifest();
  m.transitions.assign(static_cast<std::size_t>(np::atlas::kMaxTransitionsPerFrame) * 10 + 1, {1, 7, 0.25});
  np::Diagnostics diag;
  np::atlas::from_json(np::atlas::to_json(m), "atlas.json", diag);
  REQUIRE(diag.size() == 1);
  CHECK(diag.items()[0].key == "loop.transitions");
  CHECK(mentions(problems(m), "loop.transitions"));
  m.transitions.resize(static_cast<std::size_t>(np::atlas::kMaxTransitionsPerFrame) * 10);
  CHECK(problems(m).empty());
}

TEST_CASE("an error line quotes at most 40 characters of a huge token", "[manifest][bounds]") {
  Manifest m = sample_manifest();
  m.loop_mode = std::string(1 << 20, 'x');
  nlohmann::json j = np::atlas::to_json(m);
  np::Diagnostics diag;
  np::atlas::from_json(j, "atlas.json", diag);
  REQUIRE(diag.size() == 1);
  CHECK(np::format(diag.items()[0]).size() < 200);
  CHECK(np::format(diag.items()[0]).find(std::string(37, 'x') + "...") != std::string::npos);
  j["format"] = std::string(1 << 20, 'y');
  np::Diagnostics foreign;
  np::atlas::from_json(j, "atlas.json", foreign);
  REQUIRE(foreign.size() == 1);
  CHECK(np::format(foreign.items()[0]).size() < 300);
}
