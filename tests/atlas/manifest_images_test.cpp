#include <catch2/catch.hpp>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "atlas/diagnostics.hpp"
#include "atlas/manifest_images.hpp"
#include "tests/support/temp_dir.hpp"

namespace fs = std::filesystem;
using np::atlas::Manifest;

namespace {

/// Writes a 3-frame atlas of 4x2 px frames on one 2x2 page; pixel values encode (frame, x, y).
Manifest write_tiny_atlas(const fs::path& dir, int page_w = 8, int page_h = 4) {
  Manifest m;
  m.frame_width_px = 4;
  m.frame_height_px = 2;
  m.extent_m = 0.3;
  m.height_scale_m = 1e-5;
  m.fps = 10.0;
  m.frame_count = 3;
  m.pages = {{"color-000.png", "normal-000.png", "height-000.png", 0, 2, 2}};
  m.centroid_uv = {{0.5, 0.5}, {0.5, 0.5}, {0.5, 0.5}};
  cv::Mat color(page_h, page_w, CV_8UC4, cv::Scalar(0, 0, 0, 0));
  cv::Mat normal(page_h, page_w, CV_8UC3, cv::Scalar(128, 128, 255));
  cv::Mat height(page_h, page_w, CV_16UC1, cv::Scalar(0));
  for (int y = 0; y < page_h; ++y) {
    for (int x = 0; x < page_w; ++x) {
      color.at<cv::Vec4b>(y, x) = cv::Vec4b(static_cast<uchar>(x), static_cast<uchar>(y), 200, 255);  // BGRA
      height.at<std::uint16_t>(y, x) = static_cast<std::uint16_t>(1000 * y + x);
    }
  }
  cv::imwrite((dir / "color-000.png").string(), color);
  cv::imwrite((dir / "normal-000.png").string(), normal);
  cv::imwrite((dir / "height-000.png").string(), height);
  np::atlas::write_manifest(m, dir);
  return m;
}

/// The first line of load_atlas's error for `dir` and what reached fd 2 meanwhile (libpng and
/// OpenCV print there on their own; the user must see only our line).
std::pair<std::string, std::string> error_and_stderr(const fs::path& dir) {
  const fs::path log = dir / "stderr.txt";
  std::fflush(stderr);
  const int saved = ::dup(2);
  const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  ::dup2(fd, 2);
  ::close(fd);
  std::string what;
  try {
    np::atlas::load_atlas(dir);
  } catch (const np::UserError& e) {
    what = e.what();
  }
  std::fflush(stderr);
  ::dup2(saved, 2);
  ::close(saved);
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  return {what, text.str()};
}

}  // namespace

TEST_CASE("load_atlas decodes pages into RGBA / RGB / uint16 buffers", "[manifest][images]") {
  np::test::TempDir dir("atlas-images");
  write_tiny_atlas(dir.path());
  const np::atlas::LoadedAtlas a = np::atlas::load_atlas(dir.path());
  REQUIRE(a.pages.size() == 1);
  const auto& p = a.pages[0];
  CHECK(p.width_px == 8);
  CHECK(p.height_px == 4);
  // pixel (x=5, y=3): file BGRA (5, 3, 200, 255) -> RGBA (200, 3, 5, 255)
  const std::size_t i = (3 * 8 + 5);
  CHECK(p.color[i * 4 + 0] == 200);
  CHECK(p.color[i * 4 + 1] == 3);
  CHECK(p.color[i * 4 + 2] == 5);
  CHECK(p.color[i * 4 + 3] == 255);
  CHECK(p.normal[i * 3 + 0] == 255);  // BGR (128,128,255) -> RGB (255,128,128)
  CHECK(p.height[i] == 3005);

  // frame 2 is the page's bottom-left frame: page pixel (x, 2 + y)
  const np::atlas::LayerImages f = np::atlas::copy_frame(a, 2);
  CHECK(f.width_px == 4);
  CHECK(f.height_px == 2);
  CHECK(f.height[1 * 4 + 3] == 3003);
  CHECK(f.color[(1 * 4 + 3) * 4 + 2] == 3);
}

TEST_CASE("load_atlas rejects a page whose size disagrees with the manifest", "[manifest][images]") {
  np::test::TempDir dir("atlas-images");
  write_tiny_atlas(dir.path(), 8, 6);
  try {
    np::atlas::load_atlas(dir.path());
    FAIL("expected a UserError");
  } catch (const np::UserError& e) {
    CHECK(e.code() == np::ExitCode::kBadInput);
    CHECK(std::string(e.what()).find("color-000.png") != std::string::npos);
  }
}

TEST_CASE("load_atlas rejects a page that is not an image", "[manifest][images]") {
  np::test::TempDir dir("atlas-images");
  write_tiny_atlas(dir.path());
  dir.write("height-000.png", "not a png");
  CHECK_THROWS_AS(np::atlas::load_atlas(dir.path()), np::UserError);
}

TEST_CASE("a page's PNG header is checked against the manifest before decoding", "[manifest][images][bounds]") {
  np::test::TempDir dir("atlas-header");
  write_tiny_atlas(dir.path());
  // A header claiming 16384 x 16384 px with no pixel data behind it: refused from the header.
  std::string png = "\x89PNG\r\n\x1a\n";
  png += std::string("\0\0\0\x0dIHDR\0\0\x40\0\0\0\x40\0\x08\x06\0\0\0", 21) + std::string(4, '\0');
  dir.write("color-000.png", png);
  const auto [what, err] = error_and_stderr(dir.path());
  CHECK(what.find("color-000.png") != std::string::npos);
  CHECK(what.find("16384x16384 px but the manifest says 8x4") != std::string::npos);
  CHECK(err.empty());
}

TEST_CASE("a page that is not a PNG is refused by its signature", "[manifest][images][bounds]") {
  np::test::TempDir dir("atlas-jpeg");
  write_tiny_atlas(dir.path());
  cv::Mat normal(4, 8, CV_8UC3, cv::Scalar(128, 128, 255));
  cv::imwrite((dir / "normal.jpg").string(), normal);
  fs::rename(dir / "normal.jpg", dir / "normal-000.png");
  const auto [what, err] = error_and_stderr(dir.path());
  CHECK(what.find("normal-000.png: error: is not a PNG file") != std::string::npos);
  CHECK(err.empty());
}

TEST_CASE("a truncated page gives our one line and nothing from libpng or OpenCV", "[manifest][images][bounds]") {
  np::test::TempDir dir("atlas-truncated");
  write_tiny_atlas(dir.path(), 8, 4);
  cv::Mat big(4, 8, CV_16UC1);
  cv::randu(big, 0, 65535);
  cv::imwrite((dir / "height-000.png").string(), big);
  fs::resize_file(dir / "height-000.png", fs::file_size(dir / "height-000.png") - 20);
  const auto [what, err] = error_and_stderr(dir.path());
  CHECK(what.find("height-000.png: error: cannot be decoded") != std::string::npos);
  CHECK(err.empty());
}

TEST_CASE("the decoded size of all pages is budgeted before decoding any", "[manifest][images][bounds]") {
  np::test::TempDir dir("atlas-budget");
  write_tiny_atlas(dir.path());
  // Eight 4096 px pages naming the same small files: within every per-page limit, 1.1 GiB decoded.
  Manifest m = np::atlas::load_manifest(dir.path());
  m.frame_width_px = 4096;
  m.frame_height_px = 4096;
  m.frame_count = 8;
  m.pages.clear();
  for (int i = 0; i < 8; ++i) m.pages.push_back({"color-000.png", "normal-000.png", "height-000.png", i, 1, 1});
  m.centroid_uv.assign(8, {0.5, 0.5});
  np::atlas::write_manifest(m, dir.path());
  REQUIRE(np::atlas::decoded_bytes(m) > np::atlas::kMaxDecodedBytes);
  const auto [what, err] = error_and_stderr(dir.path());
  CHECK(what.find("atlas.json: error: pages: the pages decode to 1152 MiB") != std::string::npos);
  CHECK(err.empty());
}

TEST_CASE("a page that cannot be read is reported as unreadable, exit 3", "[manifest][images][bounds]") {
  np::test::TempDir dir("atlas-unreadable");
  write_tiny_atlas(dir.path());
  fs::permissions(dir.path(), fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                                  fs::perms::others_read | fs::perms::others_exec);
  for (const char* f : {"atlas.json", "color-000.png", "normal-000.png"}) {
    fs::permissions(dir / f, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read | fs::perms::others_read);
  }
  fs::permissions(dir / "height-000.png", fs::perms::none);
  // Root reads any file, so the check runs in a child that drops to an unprivileged user.
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    if (::geteuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0)) ::_exit(100);
    try {
      np::atlas::load_atlas(dir.path());
    } catch (const np::UserError& e) {
      const bool named = std::string(e.what()).find("height-000.png: error: exists but cannot be read") != std::string::npos;
      ::_exit(named ? np::to_int(e.code()) : 101);
    }
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  REQUIRE(WIFEXITED(status));
  if (WEXITSTATUS(status) == 100) {
    WARN("cannot drop privileges to test an unreadable page; skipped");
    return;
  }
  CHECK(WEXITSTATUS(status) == np::to_int(np::ExitCode::kIo));
}
