#include <catch2/catch.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "atlas/diagnostics.hpp"
#include "atlas/interrupt.hpp"
#include "atlas/manifest_images.hpp"
#include "bake/render/atlas_writer.hpp"
#include "tests/bake/render/clip_fixtures.hpp"
#include "tests/support/temp_dir.hpp"

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

np::render::AtlasOptions small_options(int threads = 1) {
  np::render::AtlasOptions o;
  o.frame_size_px = 64;
  o.supersample = 2;
  o.threads = threads;
  o.source_clip = "clip.h5";
  o.source_sha256 = std::string(64, '0');
  return o;
}

np::ExitCode code_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const np::UserError& e) {
    return e.code();
  }
  return np::ExitCode::kOk;
}

/// Pixels of atlas frame `frame` that differ from a fresh render_frame (-1 if nothing is covered).
int frame_mismatches(const np::atlas::LoadedAtlas& a, const np::clip::Clip& clip, const np::render::AtlasOptions& o,
                     int frame) {
  const int n = o.frame_size_px;
  const np::render::AtlasRenderer r(clip, {}, o);
  cv::Mat color(n, n, CV_8UC4), normal(n, n, CV_8UC3), height(n, n, CV_16UC1);
  np::render::RenderScratch scratch;
  r.render_frame(frame, scratch, {color, normal, height});
  const auto f = np::atlas::copy_frame(a, frame);
  int mismatches = 0, covered = 0;
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      const cv::Vec4b c = color.at<cv::Vec4b>(y, x);
      const std::size_t k = static_cast<std::size_t>(y) * n + static_cast<std::size_t>(x);
      if (c[3] > 0) ++covered;
      if (f.color[4 * k] != c[2] || f.color[4 * k + 1] != c[1] || f.color[4 * k + 2] != c[0] ||
          f.color[4 * k + 3] != c[3] || f.height[k] != height.at<std::uint16_t>(y, x) ||
          f.normal[3 * k] != normal.at<cv::Vec3b>(y, x)[2] || f.normal[3 * k + 2] != normal.at<cv::Vec3b>(y, x)[0]) {
        ++mismatches;
      }
    }
  }
  return covered == 0 ? -1 : mismatches;
}

}  // namespace

TEST_CASE("plan_layout tiles frames into pages of at most 4096 px", "[render][atlas]") {
  const auto a = np::render::plan_layout(280, 256);
  CHECK(a.cols == 16);
  CHECK(a.rows_full == 16);
  CHECK(a.pages == 2);
  const auto b = np::render::plan_layout(280, 128);
  CHECK(b.cols == 32);
  CHECK(b.rows_full == 9);
  CHECK(b.pages == 1);
  const auto c = np::render::plan_layout(3, 4096);
  CHECK(c.cols == 1);
  CHECK(c.pages == 3);
  const auto e = np::render::plan_layout(280, 256, 1024);
  CHECK(e.cols == 4);
  CHECK(e.pages == 18);
  const auto d = np::render::plan_layout(5, 64);
  CHECK(d.cols == 5);
  CHECK(d.rows_full == 1);
}

TEST_CASE("write_atlas writes pages and a manifest the atlas library reads back", "[render][atlas]") {
  np::test::TempDir dir("atlas-writer");
  const auto clip = np::test::make_stirred_clip(10, 6, 30, 20);
  auto o = small_options();
  o.frame_size_px = 128;
  const auto m = np::render::write_atlas(clip, {}, o, dir / "atlas");
  REQUIRE(m.pages.size() == 1);
  CHECK(m.pages[0].cols == 30);
  CHECK(m.pages[0].rows == 1);
  const np::atlas::LoadedAtlas a = np::atlas::load_atlas(dir / "atlas");
  CHECK(a.manifest.frame_count == 30);
  CHECK(a.manifest.extent_m == Approx(0.325));
  CHECK(a.manifest.source_clip == "clip.h5");
  REQUIRE(a.manifest.centroid_uv.size() == 30);
  CHECK(a.manifest.centroid_uv[7][0] == Approx(0.5 + clip.centroid[21] / 0.325));
  CHECK(a.manifest.centroid_uv[7][1] == Approx(0.5 - clip.centroid[22] / 0.325));
  CHECK(a.manifest.loop_mode == "pingpong");
  CHECK_FALSE(a.manifest.transitions.empty());  // the clip repeats every 20 frames
  // Frame 21 decodes to what render_frame draws, byte for byte.
  CHECK(frame_mismatches(a, clip, o, 21) == 0);

  // Nothing but the atlas is left next to it.
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.path())) ++entries;
  CHECK(entries == 1);
}

TEST_CASE("an atlas spreads over several pages when one page is full", "[render][atlas]") {
  np::test::TempDir dir("atlas-pages");
  const auto clip = np::test::make_stirred_clip(6, 6, 5, 20);
  auto o = small_options(2);
  o.frame_size_px = 128;
  o.max_page_px = 300;  // 2 x 2 frames per page: 5 frames = 4 + 1
  const auto m = np::render::write_atlas(clip, {}, o, dir / "atlas");
  REQUIRE(m.pages.size() == 2);
  CHECK(m.pages[1].first_frame == 4);
  CHECK(m.pages[1].cols == 2);
  CHECK(m.pages[1].rows == 1);
  const auto a = np::atlas::load_atlas(dir / "atlas");
  CHECK(a.pages[0].width_px == 256);
  CHECK(a.pages[0].height_px == 256);
  CHECK(a.pages[1].height_px == 128);
  CHECK(frame_mismatches(a, clip, o, 4) == 0);
  CHECK(frame_mismatches(a, clip, o, 3) == 0);
}

TEST_CASE("the atlas is identical for 1 and 3 threads", "[render][atlas]") {
  np::test::TempDir dir("atlas-threads");
  const auto clip = np::test::make_stirred_clip(10, 6, 17, 20);
  np::render::write_atlas(clip, {}, small_options(1), dir / "one");
  np::render::write_atlas(clip, {}, small_options(3), dir / "three");
  for (const char* f : {"color-000.png", "normal-000.png", "height-000.png", "atlas.json"}) {
    const std::string a = slurp(dir / "one" / f);
    CHECK(a.size() > 100);
    CHECK(a == slurp(dir / "three" / f));
  }
}

TEST_CASE("a pile off the pan's centre is framed whole: no strand is cut at a frame border", "[render][atlas]") {
  // A 19 cm noodle across a 20 cm pan and a clump of six short ones near its right rim pull the
  // centroid to x = 6.4 cm: a pan-diameter frame centred there would cut the long one at -3.6 cm.
  const double d = 0.004;
  std::vector<np::test::Strand> strands{{-0.095, 0.0, d / 2, 0.095, 0.0, d / 2, d}};
  for (int k = 0; k < 6; ++k) strands.push_back({0.06, -0.03 + 0.012 * k, d / 2, 0.09, -0.03 + 0.012 * k, d / 2, d});
  const auto clip = np::test::make_clip(strands);
  REQUIRE(clip.centroid[0] == Approx(0.075 * 36 / 42).epsilon(1e-5));
  auto o = small_options();
  o.frame_size_px = 256;
  o.supersample = 4;
  const np::render::AtlasRenderer r(clip, {}, o);
  const double extent = r.manifest().extent_m;
  // Wide enough for the long noodle's far end (15.9 cm + its radius from the centroid) and 1.5 px.
  CHECK(extent == Approx(2.0 * (0.095 + clip.centroid[0] + d / 2) / (1.0 - 3.0 / 256)).epsilon(1e-6));
  cv::Mat color(256, 256, CV_8UC4), normal(256, 256, CV_8UC3), height(256, 256, CV_16UC1);
  np::render::RenderScratch scratch;
  r.render_frame(0, scratch, {color, normal, height});
  int border = 0;
  double covered_px = 0.0;
  for (int y = 0; y < 256; ++y) {
    for (int x = 0; x < 256; ++x) {
      const int a = color.at<cv::Vec4b>(y, x)[3];
      covered_px += a / 255.0;
      if ((x == 0 || y == 0 || x == 255 || y == 255) && a > 0) ++border;
    }
  }
  CHECK(border == 0);
  // All of every noodle is drawn: as many samples as lie within d/2 of a strand's axis (top-down
  // stadiums), counted here from the strands themselves over the whole 1024 x 1024 sample grid.
  const int n = 256 * 4;
  long inside = 0;
  for (int j = 0; j < n; ++j) {
    const double y = clip.centroid[1] - ((j + 0.5) / n - 0.5) * extent;
    for (int i = 0; i < n; ++i) {
      const double x = clip.centroid[0] + ((i + 0.5) / n - 0.5) * extent;
      for (const auto& st : strands) {
        const double cx = std::clamp(x, st.x0, st.x1);
        if ((x - cx) * (x - cx) + (y - st.y0) * (y - st.y0) <= d * d / 4) {
          ++inside;
          break;
        }
      }
    }
  }
  CHECK(covered_px * 16 == Approx(static_cast<double>(inside)).margin(16.0));
  // Every mass lies inside the frame where centroid_uv and extent_m place it.
  const auto& c = r.manifest().centroid_uv[0];
  for (int i = 0; i < clip.mass_count(); ++i) {
    const double col = (0.5 + clip.positions[3 * i] / extent - c[0]) * 256 + 128;
    const double row = (0.5 - clip.positions[3 * i + 1] / extent - c[1]) * 256 + 128;
    CHECK(col > 1.5);
    CHECK(col < 254.5);
    CHECK(row > 1.5);
    CHECK(row < 254.5);
  }
}

TEST_CASE("a pile whose frames fit the pan's diameter keeps it as the extent", "[render][atlas]") {
  const auto clip = np::test::make_clip({{-0.05, 0.02, 0.002, 0.05, 0.02, 0.002, 0.004}}, 0.1, 3);
  CHECK(np::render::frame_extent_for(clip, 64) == 0.2);
  const np::render::AtlasRenderer r(clip, {}, small_options());
  CHECK(r.manifest().extent_m == 0.2);
  CHECK(r.renderer().extent_m() == 0.2);
}

TEST_CASE("bad render inputs are one-line errors with DESIGN.md exit codes and leave no atlas", "[render][atlas]") {
  np::test::TempDir dir("atlas-bad");
  const auto clip = np::test::make_stirred_clip(4, 6, 3, 20);
  const fs::path out = dir / "atlas";
  auto o = small_options();
  o.frame_size_px = 63;
  CHECK(code_of([&] { np::render::write_atlas(clip, {}, o, out); }) == np::ExitCode::kBadInput);
  o.frame_size_px = 0;
  CHECK(code_of([&] { np::render::write_atlas(clip, {}, o, out); }) == np::ExitCode::kBadInput);
  o.frame_size_px = 8192;
  CHECK(code_of([&] { np::render::write_atlas(clip, {}, o, out); }) == np::ExitCode::kBadInput);
  auto empty = clip;
  empty.time_s.clear();
  empty.positions.clear();
  empty.centroid.clear();
  CHECK(code_of([&] { np::render::write_atlas(empty, {}, small_options(), out); }) == np::ExitCode::kBadInput);
  auto blown = clip;
  blown.positions[5] = std::numeric_limits<float>::quiet_NaN();
  CHECK(code_of([&] { np::render::write_atlas(blown, {}, small_options(), out); }) == np::ExitCode::kBadInput);
  CHECK(code_of([&] { np::render::write_atlas(clip, {}, small_options(), dir / "missing" / "atlas"); }) ==
        np::ExitCode::kIo);
  CHECK_FALSE(fs::exists(out));
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.path())) ++entries;
  CHECK(entries == 0);
  try {
    o.frame_size_px = 63;
    np::render::write_atlas(clip, {}, o, out);
  } catch (const np::UserError& e) {
    const std::string line = e.what();
    CHECK(line.find("--frame-size") != std::string::npos);
    CHECK(line.find("fix:") != std::string::npos);
    CHECK(line.find('\n') == std::string::npos);
  }
}

TEST_CASE("an interrupted render leaves nothing behind and reports exit 130", "[render][atlas]") {
  np::test::TempDir dir("atlas-interrupt");
  const auto clip = np::test::make_stirred_clip(4, 6, 10, 20);
  np::request_interrupt();
  const auto code = code_of([&] { np::render::write_atlas(clip, {}, small_options(), dir / "atlas"); });
  np::clear_interrupt();
  CHECK(code == np::ExitCode::kInterrupted);
  CHECK_FALSE(fs::exists(dir / "atlas"));
  CHECK(fs::is_empty(dir.path()));
}

TEST_CASE("write_atlas replaces an old atlas but never a directory that is not one", "[render][atlas]") {
  np::test::TempDir dir("atlas-replace");
  const auto clip = np::test::make_stirred_clip(4, 6, 3, 20);
  np::render::write_atlas(clip, {}, small_options(), dir / "atlas");
  std::ofstream(dir / "atlas" / "stale.txt") << "old";
  np::render::write_atlas(clip, {}, small_options(), dir / "atlas/");  // trailing slash: same directory
  CHECK_FALSE(fs::exists(dir / "atlas" / "stale.txt"));
  CHECK(fs::exists(dir / "atlas" / "atlas.json"));

  fs::create_directories(dir / "mine");
  std::ofstream(dir / "mine" / "precious.h5") << "data";
  CHECK(code_of([&] { np::render::write_atlas(clip, {}, small_options(), dir / "mine"); }) == np::ExitCode::kBadInput);
  CHECK(fs::exists(dir / "mine" / "precious.h5"));
  std::ofstream(dir / "file") << "x";
  CHECK(code_of([&] { np::render::write_atlas(clip, {}, small_options(), dir / "file"); }) == np::ExitCode::kBadInput);
  fs::create_directories(dir / "empty");
  np::render::write_atlas(clip, {}, small_options(), dir / "empty");
  CHECK(fs::exists(dir / "empty" / "atlas.json"));
}
