#include <catch2/catch.hpp>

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
