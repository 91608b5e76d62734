// The real `player` binary, headless, on the tests' tiny atlas: exit codes, one-line errors, and
// real numbers on the rendered PNGs.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <opencv2/imgcodecs.hpp>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <thread>
#include <fstream>
#include <sstream>

#include "atlas/manifest_io.hpp"
#include "tests/player/app/tiny_atlas.hpp"
#include "tests/support/run_command.hpp"
#include "tests/support/small_disk.hpp"
#include "tests/support/temp_dir.hpp"
#include "tests/support/video_probe.hpp"

namespace fs = std::filesystem;
using np::test::run_command;

namespace {

std::string player() { return (np::test::binary_dir() / "player" / "app" / "player").string(); }
std::string trace(const std::string& name) { return (np::test::source_dir() / "data" / "traces" / (name + ".trace")).string(); }

np::test::CommandResult play(const fs::path& atlas, const std::string& input, int frames, const fs::path& out,
                             std::vector<std::string> extra = {}) {
  std::vector<std::string> argv{player(), "--atlas", atlas.string(), "--input", input, "--headless",
                                "--frames", std::to_string(frames), "--size", "320x240", "--quiet"};
  if (!out.empty()) {
    argv.push_back("--out");
    argv.push_back(out.string());
  }
  argv.insert(argv.end(), extra.begin(), extra.end());
  return run_command(argv, 240.0);
}

// Noodle pixels: the atlas's cream strands (blue/red in [0.55, 0.95]); the food base under them is
// orange (< 0.5), the pan grey (> 1).
std::pair<int, int> noodle_pixels_left_right(const fs::path& png) {
  const cv::Mat img = cv::imread(png.string(), cv::IMREAD_COLOR);
  REQUIRE_FALSE(img.empty());
  int left = 0;
  int right = 0;
  for (int y = 0; y < img.rows; ++y) {
    for (int x = 0; x < img.cols; ++x) {
      const cv::Vec3b p = img.at<cv::Vec3b>(y, x);  // BGR
      const double r = p[2];
      const double b = p[0];
      if (r > 100 && b / r > 0.55 && b / r < 0.95) (x < img.cols / 2 ? left : right)++;
    }
  }
  return {left, right};
}

std::string read_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

int line_count(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

}  // namespace

TEST_CASE("player --help answers with the CLI", "[e2e][player]") {
  const auto r = run_command({player(), "--help"}, 30.0);
  CHECK(r.exit_code == 0);
  for (const char* opt : {"--atlas", "--config", "--input", "--headless", "--frames", "--out", "--record", "--stats"}) {
    CHECK(r.out.find(opt) != std::string::npos);
  }
}

TEST_CASE("tilt_left gathers the noodles on the left of the pan - tilt_right on the right", "[e2e][player]") {
  np::test::TempDir dir("player-tilt");
  const fs::path atlas = np::test::write_tiny_atlas(dir / "atlas");
  const auto l = play(atlas, "replay:" + trace("tilt_left"), 150, dir / "left");
  REQUIRE(l.exit_code == 0);
  const auto r = play(atlas, "replay:" + trace("tilt_right"), 150, dir / "right");
  REQUIRE(r.exit_code == 0);
  const auto [ll, lr] = noodle_pixels_left_right(dir / "left" / "frame_00149.png");
  const auto [rl, rr] = noodle_pixels_left_right(dir / "right" / "frame_00149.png");
  const auto [l0, r0] = noodle_pixels_left_right(dir / "left" / "frame_00000.png");
  INFO("start " << l0 << "/" << r0 << ", tilt_left " << ll << "/" << lr << ", tilt_right " << rl << "/" << rr);
  CHECK(std::abs(l0 - r0) < 0.15 * (l0 + r0));  // level at the start: about even
  CHECK(ll > 1.3 * lr);
  CHECK(rr > 1.3 * rl);
}

TEST_CASE("a replayed trace gives identical frames twice - a recording replays the same", "[e2e][player]") {
  np::test::TempDir dir("player-det");
  const fs::path atlas = np::test::write_tiny_atlas(dir / "atlas");
  REQUIRE(play(atlas, "replay:" + trace("stir"), 40, dir / "a", {"--record", (dir / "rec.trace").string()}).exit_code == 0);
  REQUIRE(play(atlas, "replay:" + trace("stir"), 40, dir / "b").exit_code == 0);
  REQUIRE(play(atlas, "replay:" + (dir / "rec.trace").string(), 40, dir / "c").exit_code == 0);
  int compared = 0;
  for (int k = 0; k < 40; k += 13) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.png", k);
    const std::string a = read_file(dir / "a" / name);
    REQUIRE_FALSE(a.empty());
    CHECK(a == read_file(dir / "b" / name));
    CHECK(a == read_file(dir / "c" / name));
    ++compared;
  }
  CHECK(compared == 4);
  // The stir moved the spatula, so the frames are not trivially equal.
  CHECK(read_file(dir / "a" / "frame_00000.png") != read_file(dir / "a" / "frame_00039.png"));
}

TEST_CASE("a corrupt or missing atlas is exit 2 with one line naming the file", "[e2e][player]") {
  np::test::TempDir dir("player-atlas");
  const fs::path good = np::test::write_tiny_atlas(dir / "atlas");
  const std::string idle = "replay:" + trace("idle");

  const auto missing = play(dir / "nowhere", idle, 2, {});
  CHECK(missing.exit_code == 2);
  CHECK(line_count(missing.err) == 1);
  CHECK(missing.err.find("nowhere") != std::string::npos);

  std::string json = read_file(good / "atlas.json");
  { std::ofstream(good / "atlas.json", std::ios::trunc) << json.substr(0, json.size() / 2); }
  const auto truncated = play(good, idle, 2, {});
  CHECK(truncated.exit_code == 2);
  CHECK(line_count(truncated.err) == 1);
  CHECK(truncated.err.find("atlas.json") != std::string::npos);

  { std::ofstream(good / "atlas.json", std::ios::trunc) << json; }
  { std::ofstream(good / "color-001.png", std::ios::trunc) << "not a png"; }
  const auto bad_page = play(good, idle, 2, {});
  CHECK(bad_page.exit_code == 2);
  CHECK(line_count(bad_page.err) == 1);
  CHECK(bad_page.err.find("color-001.png") != std::string::npos);

  fs::remove(good / "normal-000.png");
  const auto no_page = play(good, idle, 2, {});
  CHECK(no_page.exit_code == 2);
  CHECK(no_page.err.find("normal-000.png") != std::string::npos);
}

TEST_CASE("bad arguments - traces and configs are exit 2 with file:line:column", "[e2e][player]") {
  np::test::TempDir dir("player-args");
  const fs::path atlas = np::test::write_tiny_atlas(dir / "atlas");

  const auto no_frames = run_command({player(), "--atlas", atlas.string(), "--headless"}, 30.0);
  CHECK(no_frames.exit_code == 2);
  CHECK(no_frames.err.find("--frames") != std::string::npos);

  const auto bad_input = run_command({player(), "--input", "joystick"}, 30.0);
  CHECK(bad_input.exit_code == 2);

  const fs::path bad_trace = dir.write("bad.trace", "noodlepan-trace 1\n0.1 wii_accel 0 0 100\n0.2 wii_gyro 0 zero 0\n");
  const auto t = play(atlas, "replay:" + bad_trace.string(), 2, {});
  CHECK(t.exit_code == 2);
  CHECK(t.err.find("bad.trace:3:16:") != std::string::npos);

  const fs::path cfg = dir.write("kiosk.yaml", "display:\n  fps: 60\n  fulscreen: true\n");
  const auto c = play(atlas, "replay:" + trace("idle"), 2, {}, {"--config", cfg.string()});
  CHECK(c.exit_code == 2);
  CHECK(c.err.find("kiosk.yaml:3:3:") != std::string::npos);
  CHECK(c.err.find("fullscreen") != std::string::npos);  // did you mean
  CHECK(line_count(c.err) == 1);

  // The largest side is a 4K display's: 8192 px frames took 760 MB and 5 s each.
  const auto big =
      run_command({player(), "--atlas", atlas.string(), "--headless", "--frames", "1", "--size", "8192x64"}, 30.0);
  CHECK(big.exit_code == 2);
  CHECK(big.err.find("16..4096") != std::string::npos);
  CHECK(line_count(big.err) == 1);
}

TEST_CASE("headless out FILE.mp4 writes a video and stats prints the stage table", "[e2e][player]") {
  np::test::TempDir dir("player-mp4");
  const fs::path atlas = np::test::write_tiny_atlas(dir / "atlas");
  const auto r = play(atlas, "replay:" + trace("shake"), 30, dir / "shake.mp4", {"--stats"});
  REQUIRE(r.exit_code == 0);
  CHECK(fs::file_size(dir / "shake.mp4") > 1000);
  for (const char* row : {"input", "pan_surface", "tool_surface", "collapse_surface", "apply", "particles", "mapping", "draw",
                          "present", "fps"}) {
    CHECK(r.out.find(row) != std::string::npos);
  }
  // Nothing but the video is left in the directory (no staging file).
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.path())) ++entries;
  CHECK(entries == 2);  // atlas/ and shake.mp4
}

TEST_CASE("headless out FILE.mp4 is H.264 with every frame, and the player says so", "[e2e][player]") {
  np::test::TempDir dir("player-h264");
  const fs::path atlas = np::test::write_tiny_atlas(dir / "atlas");
  const fs::path video = dir / "tilt.mp4";
  // Not --quiet: the closing line names the codec.
  const auto r = run_command({player(), "--atlas", atlas.string(), "--input", "replay:" + trace("tilt_left"), "--headless",
                              "--frames", "24", "--size", "320x240", "--out", video.string()},
                             240.0);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  CHECK(r.err.find("player: wrote 24 frames of H.264 (avc1) to " + video.string()) != std::string::npos);
  CHECK(r.err.find("warning") == std::string::npos);
  CHECK(np::test::probe_video(video) == np::test::VideoProbe::h264(24, 320, 240));
}

TEST_CASE("with no Wii Remote the player keeps running and shows the connect notice", "[e2e][player]") {
  np::test::TempDir dir("player-wii");
  const fs::path atlas = np::test::write_tiny_atlas(dir / "atlas");
  const auto r = play(atlas, "wiimote", 5, dir / "wii");
  REQUIRE(r.exit_code == 0);  // no device, no udev even: never an error, never a hang
  REQUIRE(play(atlas, "replay:" + trace("idle"), 5, dir / "idle").exit_code == 0);
  const cv::Mat wii = cv::imread((dir / "wii" / "frame_00004.png").string());
  const cv::Mat idle = cv::imread((dir / "idle" / "frame_00004.png").string());
  REQUIRE_FALSE(wii.empty());
  int bright_text = 0;
  int bright_plain = 0;
  for (int y = 0; y < 40; ++y) {
    for (int x = 0; x < wii.cols; ++x) {
      bright_text += wii.at<cv::Vec3b>(y, x)[2] > 200;
      bright_plain += idle.at<cv::Vec3b>(y, x)[2] > 200;
    }
  }
  CHECK(bright_text > 100);  // the notice's letters
  CHECK(bright_plain == 0);
}

// ---- issue 17: a clip set -------------------------------------------------------------------

namespace {

using np::atlas::MotionAxis;
using np::atlas::MotionDescriptor;
using np::atlas::MotionKind;
using np::atlas::MotionSense;

/// rest (cream strands) and swing_x (rosy, denser strands), 12 frames each; with `transitions`,
/// every 3rd frame of each looks like frame f + 1 of the other.
fs::path write_set(const fs::path& dir, bool transitions) {
  np::test::TinyAtlasSpec rest;
  np::test::TinyAtlasSpec swing;
  swing.strands = 11;
  swing.strand_bgr = {150, 150, 240};
  std::vector<np::atlas::SetTransition> t;
  for (int from = 0; transitions && from < 2; ++from)
    for (int f = 0; f < 12; f += 3) t.push_back({from, f, 1 - from, (f + 1) % 12, 0.25 + 0.01 * f});
  const MotionDescriptor swinging{MotionKind::kSwing, MotionAxis::kX, MotionSense::kNone, 1.5, 0.1};
  return np::test::write_tiny_set(dir, {{"rest", rest, MotionDescriptor{}}, {"swing_x", swing, swinging}}, t);
}

int frame_of_switch(const std::string& out) {
  const auto at = out.find("switch t=");
  if (at == std::string::npos) return -1;
  return static_cast<int>(std::lround(std::stod(out.substr(at + 9)) * 60.0)) - 1;  // frame k ends at (k + 1) / 60 s
}

}  // namespace

TEST_CASE("a set: swinging switches to the swing clip through a transition, logged, bit-identical twice", "[e2e][player]") {
  np::test::TempDir dir("player-set");
  const fs::path set = write_set(dir / "set", true);
  const auto a = play(set, "replay:" + trace("swing_x"), 110, dir / "a", {"--stats"});
  INFO(a.err << a.out);
  REQUIRE(a.exit_code == 0);
  for (const char* row : {"recognition", "switching", "switches 1", "rest -> swing_x", "transition cost 0.2", "clip swing_x"})
    CHECK(a.out.find(row) != std::string::npos);
  const auto b = play(set, "replay:" + trace("swing_x"), 110, dir / "b");
  REQUIRE(b.exit_code == 0);
  const int k = frame_of_switch(a.out);
  REQUIRE(k > 0);
  REQUIRE(k < 108);
  for (int f : {0, k - 1, k, k + 1, 109}) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.png", f);
    const std::string pa = read_file(dir / "a" / name);
    REQUIRE_FALSE(pa.empty());
    CHECK(pa == read_file(dir / "b" / name));
  }
}

TEST_CASE("a set without transitions cross-fades: no black and no doubled frame", "[e2e][player]") {
  np::test::TempDir dir("player-fade");
  const fs::path set = write_set(dir / "set", false);
  const auto r = play(set, "replay:" + trace("swing_x"), 120, dir / "f", {"--stats"});
  INFO(r.out);
  REQUIRE(r.exit_code == 0);
  CHECK(r.out.find(" fade") != std::string::npos);
  const int k = frame_of_switch(r.out);
  REQUIRE(k > 0);
  // Strand pixels (bright: either clip's colour) and dark food pixels before, half way through
  // and after the 0.4 s (24-frame) fade.
  const auto count = [&](int f) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.png", f);
    const cv::Mat img = cv::imread((dir / "f" / name).string(), cv::IMREAD_COLOR);
    REQUIRE_FALSE(img.empty());
    int bright = 0;
    for (int y = 0; y < img.rows; ++y)
      for (int x = 0; x < img.cols; ++x) bright += img.at<cv::Vec3b>(y, x)[2] > 150;
    return bright;
  };
  const int before = count(k - 1), mid = count(k + 12), after = count(std::min(k + 26, 119));
  INFO("strand pixels before " << before << ", mid-fade " << mid << ", after " << after);
  CHECK(mid >= 0.8 * std::min(before, after));  // never darker than the clips it blends
  CHECK(mid <= 1.2 * std::max(before, after));  // never both at full strength
}

TEST_CASE("a bad set is exit 2 with one line naming set.json and the key", "[e2e][player]") {
  np::test::TempDir dir("player-badset");
  const fs::path set = write_set(dir / "set", true);
  const std::string idle = "replay:" + trace("idle");
  const std::string json = read_file(set / "set.json");

  { std::ofstream(set / "set.json", std::ios::trunc) << json.substr(0, json.size() / 2); }
  const auto truncated = play(set, idle, 2, {});
  CHECK(truncated.exit_code == 2);
  CHECK(line_count(truncated.err) == 1);
  CHECK(truncated.err.find("set.json") != std::string::npos);

  // The second clip's atlas re-rendered with fewer frames than set.json says.
  { std::ofstream(set / "set.json", std::ios::trunc) << json; }
  fs::remove_all(set / "swing_x" / "atlas");
  np::test::TinyAtlasSpec fewer;
  fewer.frame_count = 8;
  np::test::write_tiny_atlas(set / "swing_x" / "atlas", fewer);
  const auto mismatch = play(set, idle, 2, {});
  CHECK(mismatch.exit_code == 2);
  CHECK(line_count(mismatch.err) == 1);
  CHECK(mismatch.err.find("set.json") != std::string::npos);
  CHECK(mismatch.err.find("clips[1].frame_count") != std::string::npos);

  fs::remove_all(set / "swing_x" / "atlas");
  const auto missing = play(set, idle, 2, {});
  CHECK(missing.exit_code == 2);
  CHECK(line_count(missing.err) == 1);
  CHECK(missing.err.find("clips[1].atlas") != std::string::npos);
}

TEST_CASE("a set of more clips than the player holds (a sweep) is exit 2 naming the limit", "[e2e][player]") {
  np::test::TempDir dir("player-bigset");
  std::vector<np::test::TinySetClip> clips;
  for (int i = 0; i <= np::atlas::kMaxPlayerClips; ++i)
    clips.push_back({"seed-" + std::to_string(i), np::test::TinyAtlasSpec{}, MotionDescriptor{}});
  const fs::path set = np::test::write_tiny_set(dir / "set", clips, {});
  const auto r = play(set, "replay:" + trace("idle"), 2, {});
  CHECK(r.exit_code == 2);
  CHECK(line_count(r.err) == 1);
  CHECK(r.err.find("set.json: error: clips: 65 clips are more than the 64 the player keeps on the GPU") !=
        std::string::npos);
  CHECK(r.err.find("--atlas SETDIR/<clip>/atlas") != std::string::npos);
}

TEST_CASE("out FILE.mp4 onto a full disk is exit 3 and leaves no video", "[e2e][player][disk]") {
  np::test::TempDir dir("player-full-video");
  const fs::path atlas = np::test::write_tiny_atlas(dir / "atlas");
  const np::test::SmallDisk disk(dir / "disk", 16 * 1024);
  if (!disk.mounted()) {
    WARN("cannot mount a tmpfs here; the full-disk test is skipped");
    return;
  }
  // Before: OpenCV reported nothing, and a video with no moov box was renamed into place, exit 0.
  const auto r = play(atlas, "replay:" + trace("tilt_left"), 48, disk / "tilt.mp4");
  INFO(r.err);
  CHECK(r.exit_code == 3);
  CHECK(r.err.find((disk / "tilt.mp4").string() + ": error:") != std::string::npos);
  CHECK_FALSE(fs::exists(disk / "tilt.mp4"));
  CHECK(disk.entries() == 0);  // no staging file either
}

TEST_CASE("out DIR is staged: a full disk is exit 3 and leaves no frames", "[e2e][player][disk]") {
  np::test::TempDir dir("player-full-png");
  const fs::path atlas = np::test::write_tiny_atlas(dir / "atlas");
  const np::test::SmallDisk disk(dir / "disk", 64 * 1024);
  if (!disk.mounted()) {
    WARN("cannot mount a tmpfs here; the full-disk test is skipped");
    return;
  }
  // Before: the frames that fitted stayed in DIR, looking like a finished short run.
  const auto r = play(atlas, "replay:" + trace("tilt_left"), 48, disk / "frames");
  INFO(r.err);
  CHECK(r.exit_code == 3);
  CHECK(r.err.find((disk / "frames").string()) != std::string::npos);
  CHECK(r.err.find("No space left on device") != std::string::npos);
  CHECK(r.err.find("libpng") == std::string::npos);
  CHECK(line_count(r.err) == 1);
  CHECK_FALSE(fs::exists(disk / "frames"));
  CHECK(disk.entries() == 0);
}

TEST_CASE("out DIR appears only when the run is complete and never replaces other files", "[e2e][player]") {
  np::test::TempDir dir("player-staged-png");
  const fs::path atlas = np::test::write_tiny_atlas(dir / "atlas");
  REQUIRE(play(atlas, "replay:" + trace("idle"), 3, dir / "frames").exit_code == 0);
  CHECK(fs::exists(dir / "frames" / "frame_00002.png"));
  CHECK_FALSE(fs::exists(dir / ".frames.partial"));
  // A second run replaces a previous run's frames whole.
  REQUIRE(play(atlas, "replay:" + trace("idle"), 2, dir / "frames").exit_code == 0);
  CHECK_FALSE(fs::exists(dir / "frames" / "frame_00002.png"));
  // A directory holding anything else is refused: --out . must not replace the working directory.
  const auto r = play(atlas, "replay:" + trace("idle"), 2, dir.path());
  CHECK(r.exit_code == 2);
  CHECK(r.err.find("holds files other than frame_*.png") != std::string::npos);
  CHECK(fs::exists(dir / "atlas"));
}

namespace {

/// An atlas that takes seconds to load: `pages` pages of 2048 px noise (which PNG cannot
/// compress, so decoding is slow), all naming the same three files.
fs::path write_slow_atlas(const fs::path& dir, int pages) {
  fs::create_directories(dir);
  const int n = 2048;
  cv::Mat color(n, n, CV_8UC4);
  cv::Mat normal(n, n, CV_8UC3);
  cv::Mat height(n, n, CV_16UC1);
  cv::randu(color, 0, 255);
  cv::randu(normal, 0, 255);
  cv::randu(height, 0, 65535);
  cv::imwrite((dir / "c.png").string(), color);
  cv::imwrite((dir / "n.png").string(), normal);
  cv::imwrite((dir / "h.png").string(), height);
  np::atlas::Manifest m;
  m.frame_width_px = n;
  m.frame_height_px = n;
  m.extent_m = 0.3;
  m.height_scale_m = 1e-6;
  m.fps = 28.0;
  m.frame_count = pages;
  for (int i = 0; i < pages; ++i) m.pages.push_back({"c.png", "n.png", "h.png", i, 1, 1});
  m.centroid_uv.assign(static_cast<std::size_t>(pages), {0.5, 0.5});
  np::atlas::write_manifest(m, dir);
  return dir;
}

}  // namespace

TEST_CASE("SIGTERM while the player loads an atlas exits 130 within a second", "[e2e][player][signal]") {
  np::test::TempDir dir("player-sigterm-load");
  const fs::path atlas = write_slow_atlas(dir / "atlas", 12);
  std::vector<std::string> args = {player(), "--atlas", atlas.string(), "--headless", "--frames", "5", "--size", "64x64", "-q"};
  const auto started = std::chrono::steady_clock::now();
  const pid_t pid = np::test::spawn_silenced(args, 2);
  REQUIRE(pid > 0);
  REQUIRE(np::test::wait_for_handler(pid, SIGTERM, 30.0));
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // into the pages' decoding
  INFO("signalled after " << std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count() << " s");
  const np::test::Reaped r = np::test::signal_and_reap(pid, SIGTERM);
  CHECK(r.seconds < 1.0);
  CHECK(r.exit_code == 130);  // before: the default action killed it (143)
}

TEST_CASE("with no display and no --headless the player exits 1 with a hint", "[e2e][player]") {
  np::test::TempDir dir("player-no-display");
  const fs::path atlas = np::test::write_tiny_atlas(dir / "atlas");
  // Before: SDL fell back to its offscreen driver and the player ran unseen, exit 0.
  const auto r = run_command({player(), "--atlas", atlas.string(), "--frames", "3", "--size", "64x64", "-q"}, 120.0,
                             {"DISPLAY=", "WAYLAND_DISPLAY=", "SDL_VIDEODRIVER="});
  INFO(r.err);
  CHECK(r.exit_code == 1);
  CHECK(r.err.find("player: error: there is no display") != std::string::npos);
  CHECK(r.err.find("--headless") != std::string::npos);
  // Asked for by name, the offscreen driver still runs the windowed path (docs/player.md).
  const auto named = run_command({player(), "--atlas", atlas.string(), "--frames", "3", "--size", "64x64", "-q"}, 120.0,
                                 {"DISPLAY=", "WAYLAND_DISPLAY=", "SDL_VIDEODRIVER=offscreen"});
  INFO(named.err);
  CHECK(named.exit_code == 0);
}
