#include <catch2/catch.hpp>

#include <cstdint>
#include <filesystem>
#include <vector>

#include "player/app/frame_output.hpp"
#include "tests/support/temp_dir.hpp"
#include "tests/support/video_probe.hpp"

namespace fs = std::filesystem;

namespace {

void write_frames(np::app::FrameOutput& out, int n, int width_px, int height_px) {
  std::vector<std::uint8_t> rgba(static_cast<std::size_t>(width_px) * height_px * 4);
  for (int i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < rgba.size(); ++k) rgba[k] = static_cast<std::uint8_t>(k % 4 == 3 ? 255 : 8 * i + k % 3 * 60);
    out.write(rgba);
  }
  out.finish();
}

int entries(const fs::path& dir) {
  int n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

}  // namespace

TEST_CASE("an .mp4 output is H.264 with every frame written, renamed into place", "[player][app][video]") {
  np::test::TempDir dir("frame-output");
  np::app::FrameOutput out(dir / "run.mp4", 96, 64, 30.0);
  REQUIRE(out.is_video());
  CHECK(out.codec() == "H.264 (avc1)");
  CHECK(out.notice().empty());
  CHECK_FALSE(fs::exists(dir / "run.mp4"));  // staged until finished
  write_frames(out, 15, 96, 64);
  CHECK(entries(dir.path()) == 1);
  CHECK(np::test::probe_video(dir / "run.mp4") == np::test::VideoProbe::h264(15, 96, 64));
}

TEST_CASE("an .mkv output is H.264 too, an .avi output Motion-JPEG", "[player][app][video]") {
  np::test::TempDir dir("frame-output");
  {
    np::app::FrameOutput out(dir / "run.mkv", 32, 32, 25.0);
    CHECK(out.codec() == "H.264 (avc1)");
    write_frames(out, 6, 32, 32);
  }
  {
    np::app::FrameOutput out(dir / "run.avi", 32, 32, 25.0);
    CHECK(out.codec() == "Motion-JPEG (MJPG)");
    write_frames(out, 6, 32, 32);
  }
  const auto mkv = np::test::probe_video(dir / "run.mkv");
  CHECK(mkv.fourcc == "h264");  // Matroska stores the codec, not an MP4 sample entry
  CHECK(mkv.frames_decoded == 6);
  const auto avi = np::test::probe_video(dir / "run.avi");
  CHECK(avi.fourcc == "MJPG");
  CHECK(avi.frames_decoded == 6);
  CHECK(entries(dir.path()) == 2);
}

TEST_CASE("an output dropped before finish leaves no file behind", "[player][app][video]") {
  np::test::TempDir dir("frame-output");
  {
    np::app::FrameOutput out(dir / "run.mp4", 32, 32, 25.0);
    std::vector<std::uint8_t> rgba(32 * 32 * 4, 100);
    out.write(rgba);
  }
  CHECK(entries(dir.path()) == 0);
}
