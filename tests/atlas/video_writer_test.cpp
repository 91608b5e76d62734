#include <catch2/catch.hpp>

#include <array>
#include <filesystem>

#include <opencv2/core.hpp>
#include <opencv2/core/utils/logger.hpp>
#include <opencv2/videoio.hpp>

#include "atlas/video_writer.hpp"
#include "tests/support/temp_dir.hpp"
#include "tests/support/video_probe.hpp"

namespace fs = std::filesystem;

namespace {

void write_frames(cv::VideoWriter& w, int n, int width_px, int height_px) {
  for (int i = 0; i < n; ++i) w.write(cv::Mat(height_px, width_px, CV_8UC3, cv::Scalar(10 * i, 120, 200)));
  w.release();
}

}  // namespace

TEST_CASE("video files get H.264 first, then MPEG-4 Part 2 - .avi files get Motion-JPEG", "[atlas][video]") {
  for (const char* name : {"a.mp4", "a.mkv", "dir/a.mov"}) {
    const auto codecs = np::video_codecs_for(name);
    REQUIRE(codecs.size() == 2);
    CHECK(std::string(codecs[0].fourcc) == "avc1");
    CHECK(std::string(codecs[1].fourcc) == "mp4v");
  }
  const auto avi = np::video_codecs_for("a.avi");
  REQUIRE(avi.size() == 1);
  CHECK(std::string(avi[0].fourcc) == "MJPG");
  CHECK(np::describe(np::video_codecs_for("a.mp4")) == "H.264 (avc1), MPEG-4 Part 2 (mp4v)");
}

TEST_CASE("open_video_writer writes H.264 into an .mp4 on this machine", "[atlas][video]") {
  np::test::TempDir dir("video");
  const fs::path file = dir / "a.mp4";
  cv::VideoWriter w;
  REQUIRE(np::open_video_writer(w, file, np::video_codecs_for(file), 30.0, 64, 48) == 0);
  write_frames(w, 12, 64, 48);
  CHECK(np::test::probe_video(file) == np::test::VideoProbe::h264(12, 64, 48));
}

TEST_CASE("a codec that does not open is followed by the next choice", "[atlas][video]") {
  np::test::TempDir dir("video");
  const fs::path file = dir / "a.mp4";
  // "zzzz" is no codec at all: every backend refuses it (and some print a warning).
  const std::array<np::VideoCodec, 2> codecs{{{"zzzz", "no codec"}, {"avc1", "H.264"}}};
  const auto log_level = cv::utils::logging::getLogLevel();
  cv::VideoWriter w;
  REQUIRE(np::open_video_writer(w, file, codecs, 25.0, 32, 32) == 1);
  CHECK(cv::utils::logging::getLogLevel() == log_level);  // OpenCV's log level is restored
  write_frames(w, 5, 32, 32);
  const auto p = np::test::probe_video(file);
  CHECK(p.fourcc == "avc1");
  CHECK(p.frames_decoded == 5);
  CHECK(np::video_fallback_notice(std::span(codecs).first(1), codecs[1], file) ==
        "warning: this OpenCV cannot encode no codec (zzzz); wrote H.264 (avc1) to " + file.string() + " instead");
}

TEST_CASE("when no codec opens the writer stays closed and no file is left", "[atlas][video]") {
  np::test::TempDir dir("video");
  const fs::path file = dir / "a.mp4";
  const std::array<np::VideoCodec, 1> codecs{{{"zzzz", "no codec"}}};
  cv::VideoWriter w;
  CHECK(np::open_video_writer(w, file, codecs, 25.0, 32, 32) == -1);
  CHECK_FALSE(w.isOpened());
  CHECK_FALSE(fs::exists(file));
  // Nor for a directory that does not exist.
  CHECK(np::open_video_writer(w, dir / "missing" / "a.mp4", np::video_codecs_for(file), 25.0, 32, 32) == -1);
}

TEST_CASE("video_file_problem tells a complete video from a truncated or empty one", "[atlas][video][bounds]") {
  np::test::TempDir dir("video-check");
  const fs::path file = dir / "a.mp4";
  cv::VideoWriter w;
  REQUIRE(np::open_video_writer(w, file, np::video_codecs_for(file), 30.0, 64, 48) == 0);
  write_frames(w, 12, 64, 48);
  CHECK(np::video_file_problem(file).empty());
  // A full disk cuts the file before the index FFmpeg writes last.
  const auto size = fs::file_size(file);
  fs::copy_file(file, dir / "cut.mp4");
  fs::resize_file(dir / "cut.mp4", size / 2);
  CHECK_THAT(np::video_file_problem(dir / "cut.mp4"), Catch::Contains("truncated"));
  fs::resize_file(dir / "cut.mp4", 40);  // ftyp and a bit: no moov at all
  CHECK_FALSE(np::video_file_problem(dir / "cut.mp4").empty());
  fs::resize_file(dir / "cut.mp4", 0);
  CHECK(np::video_file_problem(dir / "cut.mp4") == "is empty");
  CHECK(np::video_file_problem(dir / "missing.mp4") == "was not written");
  // Other containers need only be non-empty.
  cv::VideoWriter avi;
  REQUIRE(np::open_video_writer(avi, dir / "a.avi", np::video_codecs_for(dir / "a.avi"), 30.0, 64, 48) == 0);
  write_frames(avi, 3, 64, 48);
  CHECK(np::video_file_problem(dir / "a.avi").empty());
}
