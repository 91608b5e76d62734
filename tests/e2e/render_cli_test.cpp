// End-to-end: `bake render`, `bake info` and `bake run` as a user runs them, through the real
// binary: exit codes of DESIGN.md, one-line errors, and no partial atlas left behind.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "atlas/manifest_images.hpp"
#include "atlas/manifest_io.hpp"
#include "bake/clip/clip_io.hpp"
#include "tests/bake/render/clip_fixtures.hpp"
#include "tests/support/run_command.hpp"
#include "tests/support/small_disk.hpp"
#include "tests/support/scenes.hpp"
#include "tests/support/temp_dir.hpp"
#include "tests/support/video_probe.hpp"

namespace {

namespace fs = std::filesystem;
using np::test::run_command;

std::string bake() { return (np::test::binary_dir() / "bake/cli/bake").string(); }

/// A 12-frame clip of 6 stirred noodles written as a real clip.h5.
fs::path write_small_clip(const np::test::TempDir& dir, const std::string& name = "clip.h5") {
  np::clip::Clip c = np::test::make_stirred_clip(6, 6, 12, 8);
  c.scene_yaml = "render: {frame_size_px: 64, supersample: 2}\n";
  c.stats.contacts.assign(12, 0);
  c.stats.kinetic_energy.assign(12, 0.0);
  c.stats.max_strain.assign(12, 0.0f);
  c.stats.interpenetrations.assign(12, 0);
  const fs::path p = dir / name;
  np::clip::write_clip(c, p.string());
  return p;
}

/// The error output is exactly one line.
bool one_line(const std::string& err) {
  return !err.empty() && err.find('\n') == err.size() - 1;
}

int entries(const fs::path& dir) {
  int n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

}  // namespace

TEST_CASE("bake render writes an atlas, a preview and a contact sheet", "[e2e][render]") {
  np::test::TempDir dir("e2e-render");
  const fs::path clip = write_small_clip(dir);
  const auto r = run_command({bake(), "render", clip.string(), "-o", (dir / "atlas").string(), "--preview",
                              (dir / "preview.mp4").string(), "--progress", "none"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const np::atlas::Manifest m = np::atlas::load_manifest(dir / "atlas");
  CHECK(m.frame_count == 12);
  CHECK(m.frame_width_px == 64);  // from the scene's render section
  CHECK(m.source_clip == "clip.h5");
  CHECK(m.source_sha256.size() == 64);
  CHECK(fs::file_size(dir / "preview-contact-sheet.png") > 1000);
  // The preview is H.264 (plays in browsers) with every frame of the clip, and no warning says
  // it fell back (DESIGN.md, facts checked: this OpenCV encodes H.264).
  const auto video = np::test::probe_video(dir / "preview.mp4");
  REQUIRE(video.opened);
  CHECK(video.fourcc == "avc1");
  CHECK(video.frame_count == 12);
  CHECK(video.frames_decoded == 12);
  CHECK(r.err.find("warning") == std::string::npos);
  // Nothing staged is left: clip, atlas, video, contact sheet (+ the clip's sidecar if any).
  for (const auto& e : fs::directory_iterator(dir.path())) CHECK(e.path().filename().string()[0] != '.');
}

TEST_CASE("bake render --frame-size overrides the scene and --progress json prints JSON lines", "[e2e][render]") {
  np::test::TempDir dir("e2e-render");
  const fs::path clip = write_small_clip(dir);
  const auto r = run_command({bake(), "render", clip.string(), "-o", (dir / "atlas").string(), "--frame-size", "32",
                              "--progress", "json"});
  REQUIRE(r.exit_code == 0);
  CHECK(np::atlas::load_manifest(dir / "atlas").frame_width_px == 32);
  std::istringstream lines(r.out);
  std::string line;
  int done = 0;
  while (std::getline(lines, line)) {
    const auto j = nlohmann::json::parse(line);  // every line is JSON
    if (j["event"] == "done") {
      ++done;
      CHECK(j["frames"] == 12);
    }
  }
  CHECK(done == 1);
}

TEST_CASE("bake render --first-frame and --frame-count render a part of the clip, a range past its end is exit 2", "[e2e][render]") {
  np::test::TempDir dir("e2e-render");
  const fs::path clip = write_small_clip(dir);
  const auto part = run_command({bake(), "render", clip.string(), "-o", (dir / "part").string(), "--first-frame", "8",
                                 "--frame-count", "3", "--progress", "none"});
  INFO(part.err);
  REQUIRE(part.exit_code == 0);
  const np::atlas::Manifest m = np::atlas::load_manifest(dir / "part");
  CHECK(m.frame_count == 3);
  // The part's first frame is the clip's frame 8: the same pixels as the whole render's frame 8.
  REQUIRE(run_command({bake(), "render", clip.string(), "-o", (dir / "whole").string(), "-q"}).exit_code == 0);
  const np::atlas::LoadedAtlas a = np::atlas::load_atlas(dir / "part"), b = np::atlas::load_atlas(dir / "whole");
  CHECK(np::atlas::copy_frame(a, 0).color == np::atlas::copy_frame(b, 8).color);
  const auto past = run_command({bake(), "render", clip.string(), "-o", (dir / "bad").string(), "--first-frame", "10",
                                 "--frame-count", "3"});
  CHECK(past.exit_code == 2);
  CHECK(one_line(past.err));
  CHECK(past.err.find("--frame-count") != std::string::npos);
  CHECK_FALSE(fs::exists(dir / "bad"));
}

TEST_CASE("bake info summarises clips and atlases, as text and as JSON", "[e2e][render][info]") {
  np::test::TempDir dir("e2e-info");
  const fs::path clip = write_small_clip(dir);
  REQUIRE(run_command({bake(), "render", clip.string(), "-o", (dir / "atlas").string(), "-q"}).exit_code == 0);
  const auto a = run_command({bake(), "info", (dir / "atlas").string(), "--json"});
  REQUIRE(a.exit_code == 0);
  const auto ja = nlohmann::json::parse(a.out);
  CHECK(ja["kind"] == "atlas");
  CHECK(ja["frames"] == 12);
  CHECK(ja["pages"].size() == 1);
  const auto c = run_command({bake(), "info", clip.string(), "--json"});
  REQUIRE(c.exit_code == 0);
  const auto jc = nlohmann::json::parse(c.out);
  CHECK(jc["kind"] == "clip");
  CHECK(jc["frames"] == 12);
  CHECK(jc["strands"] == 6);
  CHECK(jc["masses"] == 36);
  const auto h = run_command({bake(), "info", (dir / "atlas").string()});
  REQUIRE(h.exit_code == 0);
  CHECK(h.out.find("12 of 64x64 px") != std::string::npos);
}

TEST_CASE("bake render rejects missing, foreign and truncated clips with exit 2 and no atlas", "[e2e][render]") {
  np::test::TempDir dir("e2e-bad");
  const fs::path clip = write_small_clip(dir);
  const std::string out = (dir / "atlas").string();

  const auto missing = run_command({bake(), "render", (dir / "nope.h5").string(), "-o", out});
  CHECK(missing.exit_code == 2);
  CHECK(one_line(missing.err));

  const fs::path text = dir.write("foreign.h5", "this is not an HDF5 file\n");
  const auto foreign = run_command({bake(), "render", text.string(), "-o", out});
  CHECK(foreign.exit_code == 2);
  CHECK(one_line(foreign.err));
  CHECK(foreign.err.find("foreign.h5") != std::string::npos);

  {  // truncated: the first half of a real clip
    std::ifstream in(clip, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(dir / "half.h5", std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  }
  const auto half = run_command({bake(), "render", (dir / "half.h5").string(), "-o", out});
  CHECK(half.exit_code == 2);
  CHECK(one_line(half.err));

  CHECK_FALSE(fs::exists(out));
  for (const auto& e : fs::directory_iterator(dir.path())) CHECK(e.path().filename().string()[0] != '.');
}

TEST_CASE("bake render rejects a clip with zero frames with exit 2", "[e2e][render]") {
  np::test::TempDir dir("e2e-empty");
  np::clip::Clip c = np::test::make_stirred_clip(3, 4, 1, 8);
  c.time_s.clear();
  c.positions.clear();
  c.centroid.clear();
  c.tools.clear();
  const fs::path p = dir / "empty.h5";
  np::clip::write_clip(c, p.string());
  const auto r = run_command({bake(), "render", p.string(), "-o", (dir / "atlas").string()});
  CHECK(r.exit_code == 2);
  CHECK(one_line(r.err));
  CHECK_FALSE(fs::exists(dir / "atlas"));
}

TEST_CASE("bake render rejects bad frame sizes and unwritable outputs", "[e2e][render]") {
  np::test::TempDir dir("e2e-args");
  const fs::path clip = write_small_clip(dir);
  const std::string out = (dir / "atlas").string();
  for (const char* size : {"63", "0", "-4", "8192"}) {
    const auto r = run_command({bake(), "render", clip.string(), "-o", out, "--frame-size", size});
    INFO(size << ": " << r.err);
    CHECK(r.exit_code == 2);
    CHECK(one_line(r.err));
    CHECK(r.err.find("--frame-size") != std::string::npos);
  }
  const auto unwritable = run_command({bake(), "render", clip.string(), "-o", (dir / "no" / "such" / "atlas").string()});
  CHECK(unwritable.exit_code == 3);
  CHECK(one_line(unwritable.err));
  CHECK_FALSE(fs::exists(out));
  CHECK(entries(dir.path()) == static_cast<int>(fs::exists(dir / "clip.xmf")) + 1);
}

TEST_CASE("bake info rejects an atlas with a missing page", "[e2e][render][info]") {
  np::test::TempDir dir("e2e-info-bad");
  const fs::path clip = write_small_clip(dir);
  REQUIRE(run_command({bake(), "render", clip.string(), "-o", (dir / "atlas").string(), "-q"}).exit_code == 0);
  fs::remove(dir / "atlas" / "height-000.png");
  const auto r = run_command({bake(), "info", (dir / "atlas").string()});
  CHECK(r.exit_code == 2);
  CHECK(one_line(r.err));
  CHECK(r.err.find("height-000.png") != std::string::npos);
  CHECK(run_command({bake(), "info", (dir / "nothing").string()}).exit_code == 2);
}

TEST_CASE("bake run simulates, renders and previews into one directory", "[e2e][render][run]") {
  np::test::TempDir dir("e2e-run");
  const fs::path scene =
      dir.write("tiny.yaml", np::test::tiny_scene("", "render: {frame_size_px: 48, supersample: 1}\n", "0.5"));
  const auto r = run_command({bake(), "run", scene.string(), "-o", (dir / "out").string(), "--progress", "none"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(fs::exists(dir / "out" / "clip.h5"));
  const auto m = np::atlas::load_manifest(dir / "out" / "atlas");
  CHECK(m.frame_width_px == 48);
  CHECK(m.frame_count == 14);
  CHECK(m.extent_m == Approx(0.16));
  CHECK(fs::exists(dir / "out" / "preview-contact-sheet.png"));
  const auto bad = run_command({bake(), "run", (dir / "missing.yaml").string(), "-o", (dir / "out2").string()});
  CHECK(bad.exit_code == 2);
}

TEST_CASE("bake render --preview onto a full disk is exit 3 and leaves no preview", "[e2e][render][disk]") {
  np::test::TempDir dir("render-full-preview");
  const fs::path clip = write_small_clip(dir);
  const np::test::SmallDisk disk(dir / "disk", 8 * 1024);
  if (!disk.mounted()) {
    WARN("cannot mount a tmpfs here; the full-disk test is skipped");
    return;
  }
  // Before: exit 3 from the contact sheet, but the preview (truncated when the disk filled during
  // the video) stayed under its final name. Either way nothing may be left now.
  const auto r = run_command({bake(), "render", clip.string(), "-o", (dir / "atlas").string(), "--preview",
                              (disk / "preview.mp4").string(), "--progress", "none"});
  INFO(r.err);
  CHECK(r.exit_code == 3);
  CHECK(r.err.find((disk / "preview").string()) != std::string::npos);
  CHECK_FALSE(fs::exists(disk / "preview.mp4"));
  CHECK_FALSE(fs::exists(disk / "preview.avi"));
  CHECK_FALSE(fs::exists(disk / "preview-contact-sheet.png"));
  // One line, ours: libpng's own "Write Error" line came first before.
  CHECK(r.err.find("libpng") == std::string::npos);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
}

TEST_CASE("bake render onto a full disk is exit 3 naming the page, and leaves no atlas", "[e2e][render][disk]") {
  np::test::TempDir dir("render-full-atlas");
  const fs::path clip = write_small_clip(dir);
  const np::test::SmallDisk disk(dir / "disk", 16 * 1024);
  if (!disk.mounted()) {
    WARN("cannot mount a tmpfs here; the full-disk test is skipped");
    return;
  }
  const auto r = run_command({bake(), "render", clip.string(), "-o", (disk / "atlas").string(), "--progress", "none"});
  INFO(r.err);
  CHECK(r.exit_code == 3);
  CHECK(r.err.find(".png: error: cannot write the page image: No space left on device") != std::string::npos);
  CHECK(r.err.find("libpng") == std::string::npos);
  CHECK(std::count(r.err.begin(), r.err.end(), '\n') == 1);
  CHECK_FALSE(fs::exists(disk / "atlas"));
  CHECK(disk.entries() == 0);
}
