#include <catch2/catch.hpp>

#include <opencv2/imgcodecs.hpp>

#include "atlas/manifest_images.hpp"
#include "bake/render/atlas_writer.hpp"
#include "bake/render/preview.hpp"
#include "bake/render/sha256.hpp"
#include "bake/scene/render_settings.hpp"
#include "tests/bake/render/clip_fixtures.hpp"
#include "tests/support/temp_dir.hpp"
#include "tests/support/video_probe.hpp"

namespace fs = std::filesystem;

namespace {

np::atlas::LoadedAtlas small_atlas(const np::test::TempDir& dir, const np::clip::Clip& clip) {
  np::render::AtlasOptions o;
  o.frame_size_px = 64;
  o.supersample = 1;
  np::render::write_atlas(clip, {}, o, dir / "atlas");
  return np::atlas::load_atlas(dir / "atlas");
}

}  // namespace

TEST_CASE("a preview frame places the noodles at the frame's recorded centroid", "[render][preview]") {
  np::test::TempDir dir("preview");
  // One 4 mm noodle along x at y = +0.05 m in a 0.1 m pan: its centroid is (0, 0.05), so in the
  // 0.2 m-wide preview it sits 0.25 * 64 = 16 px above the centre row.
  const auto clip = np::test::make_clip({{-0.04, 0.05, 0.002, 0.04, 0.05, 0.002, 0.004}});
  const auto atlas = small_atlas(dir, clip);
  const cv::Mat img = np::render::composite_frame(atlas, 0);
  REQUIRE(img.rows == 64);
  const cv::Mat bg = np::render::composite_frame(small_atlas(dir, np::test::make_clip({{0.3, 0.3, 0.002, 0.31, 0.3, 0.002, 0.004}})), 0);
  // Rows that differ from the background at the centre column.
  int lo = 64, hi = -1;
  for (int y = 0; y < 64; ++y) {
    if (img.at<cv::Vec3b>(y, 32) != bg.at<cv::Vec3b>(y, 32)) {
      lo = std::min(lo, y);
      hi = std::max(hi, y);
    }
  }
  REQUIRE(hi >= lo);
  CHECK((lo + hi + 1) / 2.0 == Approx(16.0).margin(1.0));
}

TEST_CASE("a preview draws the pan to scale when the frames cover more than the pan", "[render][preview]") {
  np::test::TempDir dir("preview");
  // A 19 cm noodle and a clump near the right rim of a 0.1 m pan: the frames widen past 0.2 m.
  std::vector<np::test::Strand> strands{{-0.095, 0.0, 0.002, 0.095, 0.0, 0.002, 0.004}};
  for (int k = 0; k < 6; ++k) strands.push_back({0.06, -0.03 + 0.012 * k, 0.002, 0.09, -0.03 + 0.012 * k, 0.002, 0.004});
  const auto atlas = small_atlas(dir, np::test::make_clip(strands));
  const double extent = atlas.manifest.extent_m;
  REQUIRE(extent > 0.3);
  const cv::Mat img = np::render::composite_frame(atlas, 0, 0.2);
  const double rim_px = 32.0 * 0.2 / extent;  // the pan's radius in preview pixels
  const cv::Vec3b floor(58, 60, 64), outside(22, 22, 24);
  CHECK(img.at<cv::Vec3b>(4, 32) == outside);  // beyond the rim above the pan's centre
  CHECK(img.at<cv::Vec3b>(static_cast<int>(32 - rim_px + 3), 32) == floor);
  CHECK(img.at<cv::Vec3b>(static_cast<int>(32 - rim_px - 3), 32) == outside);
  // Without a pan size the pan fills the image, as for atlases whose extent is the pan.
  CHECK(np::render::composite_frame(atlas, 0).at<cv::Vec3b>(4, 32) == floor);
}

TEST_CASE("write_preview writes a video (or says why not) and a contact sheet", "[render][preview]") {
  np::test::TempDir dir("preview");
  const auto atlas = small_atlas(dir, np::test::make_stirred_clip(6, 6, 20, 10));
  const auto r = np::render::write_preview(atlas, dir / "preview.mp4", 6);
  CHECK(r.contact_sheet == dir / "preview-contact-sheet.png");
  const cv::Mat sheet = cv::imread(r.contact_sheet.string());
  CHECK(sheet.cols == 4 * 64);
  CHECK(sheet.rows == 2 * 64);
  if (r.video.empty()) {
    CHECK_FALSE(r.warning.empty());
  } else {
    CHECK(fs::file_size(r.video) > 0);
    CHECK((r.codec == "avc1") == r.warning.empty());
  }
  for (const auto& e : fs::directory_iterator(dir.path())) CHECK(e.path().filename().string()[0] != '.');
}

TEST_CASE("the preview video is H.264 with every frame of the atlas", "[render][preview]") {
  // Debian 12's OpenCV 4.6 encodes H.264 through FFmpeg (DESIGN.md, facts checked): browsers play it.
  np::test::TempDir dir("preview");
  const auto atlas = small_atlas(dir, np::test::make_stirred_clip(6, 6, 17, 10));
  REQUIRE(atlas.manifest.frame_count == 17);
  const auto r = np::render::write_preview(atlas, dir / "preview.mp4", 4);
  CHECK(r.video == dir / "preview.mp4");
  CHECK(r.codec == "avc1");
  CHECK(r.warning.empty());
  CHECK(np::test::probe_video(r.video) == np::test::VideoProbe::h264(17, 64, 64));
}

TEST_CASE("sha256 matches the standard test vectors", "[render][sha256]") {
  CHECK(np::render::sha256_hex("") == "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  CHECK(np::render::sha256_hex("abc") == "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  np::test::TempDir dir("sha");
  CHECK(np::render::sha256_file(dir.write("abc.txt", "abc")) == np::render::sha256_hex("abc"));
  CHECK_THROWS_AS(np::render::sha256_file(dir / "missing"), np::UserError);
}

TEST_CASE("render settings come from the render section of a stored scene text", "[render][settings]") {
  np::Diagnostics diag;
  const auto s = np::bake::render_settings_from_scene_text(
      "scene: {name: x}\nrender:\n  frame_size_px: 128\n  light: {specular: 0.9}\n", "clip.h5", diag);
  CHECK(diag.empty());
  CHECK(s.frame_size_px == 128);
  CHECK(s.light_dir[2] == np::bake::RenderSettings{}.light_dir[2]);
  CHECK(s.specular == 0.9);
  CHECK(np::bake::render_settings_from_scene_text("", "clip.h5", diag).frame_size_px == 256);
  np::bake::render_settings_from_scene_text("render: {frame_size_px: 127, shiny: 3}\n", "clip.h5", diag);
  REQUIRE(diag.size() == 2);  // odd size, unknown key
  CHECK(diag.items()[0].file == "clip.h5");
}
