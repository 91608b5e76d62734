#include <catch2/catch.hpp>

#include <cmath>

#include "bake/render/atlas_writer.hpp"
#include "bake/render/frame_renderer.hpp"
#include "tests/bake/render/clip_fixtures.hpp"

using np::test::make_clip;
using np::test::Strand;

namespace {

struct Frame {
  cv::Mat color, normal, height;
};

/// Renders frame 0 of `clip` at `size` px (pan radius 0.1 m -> 0.2 m extent).
Frame render(const np::clip::Clip& clip, int size, int ss, np::bake::RenderSettings settings = {}) {
  np::render::AtlasOptions o;
  o.frame_size_px = size;
  o.supersample = ss;
  const np::render::AtlasRenderer r(clip, settings, o);
  Frame f{cv::Mat::zeros(size, size, CV_8UC4), cv::Mat::zeros(size, size, CV_8UC3), cv::Mat::zeros(size, size, CV_16UC1)};
  np::render::RenderScratch scratch;
  r.render_frame(0, scratch, {f.color, f.normal, f.height});
  return f;
}

double alpha(const Frame& f, int x, int y) { return f.color.at<cv::Vec4b>(y, x)[3] / 255.0; }

std::array<double, 3> normal_at(const Frame& f, int x, int y) {
  const cv::Vec3b v = f.normal.at<cv::Vec3b>(y, x);  // BGR = (z, y, x)
  return {v[2] / 127.5 - 1.0, v[1] / 127.5 - 1.0, v[0] / 127.5 - 1.0};
}

double luma(const Frame& f, int x, int y) {
  const cv::Vec4b c = f.color.at<cv::Vec4b>(y, x);
  return 0.114 * c[0] + 0.587 * c[1] + 0.299 * c[2];
}

double height_m(const Frame& f, const np::clip::Clip& clip, int x, int y) {
  return f.height.at<std::uint16_t>(y, x) * np::render::height_scale_for(clip);
}

/// Pixels where `with` is brighter than `without` by more than half the largest such difference
/// (the highlight), projected on the image-space unit direction (ux, uy) and its normal: the
/// extents along and across.
std::array<double, 2> highlight_extents(const Frame& with, const Frame& without, double ux, double uy) {
  double peak = 0.0;
  for (int y = 0; y < with.color.rows; ++y) {
    for (int x = 0; x < with.color.cols; ++x) peak = std::max(peak, luma(with, x, y) - luma(without, x, y));
  }
  double lo[2] = {1e9, 1e9}, hi[2] = {-1e9, -1e9};
  for (int y = 0; y < with.color.rows; ++y) {
    for (int x = 0; x < with.color.cols; ++x) {
      if (luma(with, x, y) - luma(without, x, y) <= 0.5 * peak) continue;
      const double p[2] = {x * ux + y * uy, -x * uy + y * ux};
      for (int k = 0; k < 2; ++k) {
        lo[k] = std::min(lo[k], p[k]);
        hi[k] = std::max(hi[k], p[k]);
      }
    }
  }
  return {hi[0] - lo[0] + 1.0, hi[1] - lo[1] + 1.0};
}

}  // namespace

TEST_CASE("a straight noodle along x renders as a band of its width at the frame centre", "[render][frame]") {
  // 4 mm noodle, 0.2 m extent at 200 px: 1 mm per pixel, so the band is 4 px tall and the
  // noodle's 100 mm length + 2 x 2 mm caps spans 104 px, centred (its centroid is the centre).
  const double d = 0.004;
  const auto clip = make_clip({{-0.05, 0.03, d / 2, 0.05, 0.03, d / 2, d}});
  const Frame f = render(clip, 200, 4);
  double coverage = 0.0;
  int first_row = -1, last_row = -1;
  for (int y = 0; y < 200; ++y) {
    coverage += alpha(f, 100, y);
    if (alpha(f, 100, y) > 0.5) {
      if (first_row < 0) first_row = y;
      last_row = y;
    }
  }
  CHECK(coverage == Approx(4.0).margin(0.1));
  CHECK(first_row == 98);
  CHECK(last_row == 101);
  int first_col = -1, last_col = -1;
  for (int x = 0; x < 200; ++x) {
    if (alpha(f, x, 100) > 0.5) {
      if (first_col < 0) first_col = x;
      last_col = x;
    }
  }
  CHECK(first_col == 48);
  CHECK(last_col == 151);
  // Height on the band's axis: the noodle's top, 4 mm.
  const np::render::AtlasRenderer r(clip, {}, {});
  CHECK(f.height.at<std::uint16_t>(99, 100) * r.manifest().height_scale_m == Approx(d).margin(1.5e-4));
  // Recorded centroid: the noodle's centre in pan uv.
  CHECK(r.manifest().centroid_uv[0][0] == Approx(0.5).margin(1e-6));
  CHECK(r.manifest().centroid_uv[0][1] == Approx(0.5 - 0.03 / 0.2).margin(1e-6));
}

TEST_CASE("the frame is centred on the centroid: a second noodle shifts the band", "[render][frame]") {
  const double d = 0.004;
  // Strand 0 along x at y = 0; strand 1 (same mass count) along x at y = -0.04: centroid y = -0.02,
  // so strand 0 sits 20 mm = 20 px above the centre.
  const auto clip = make_clip({{-0.05, 0.0, d / 2, 0.05, 0.0, d / 2, d}, {-0.05, -0.04, d / 2, 0.05, -0.04, d / 2, d}});
  const Frame f = render(clip, 200, 2);
  double sum_y = 0.0, sum_a = 0.0;
  for (int y = 60; y < 100; ++y) {
    sum_a += alpha(f, 100, y);
    sum_y += alpha(f, 100, y) * (y + 0.5);
  }
  CHECK(sum_a == Approx(4.0).margin(0.15));
  CHECK(sum_y / sum_a == Approx(80.0).margin(0.05));  // row 80 = 100 - 20
}

TEST_CASE("alpha is 0 outside noodles and 1 inside", "[render][frame]") {
  const double d = 0.004;
  const auto clip = make_clip({{-0.05, 0.0, d / 2, 0.05, 0.0, d / 2, d}});
  const Frame f = render(clip, 200, 2);
  int partial = 0;
  for (int y = 0; y < 200; ++y) {
    for (int x = 0; x < 200; ++x) {
      const double a = alpha(f, x, y);
      const bool inside_band = y >= 98 && y <= 101 && x >= 48 && x <= 151;
      const bool near_band = y >= 97 && y <= 102 && x >= 47 && x <= 152;
      if (!near_band) REQUIRE(a == 0.0);
      if (inside_band && x >= 50 && x <= 149) REQUIRE(a == 1.0);
      if (a > 0.0 && a < 1.0) ++partial;
      if (a == 0.0) REQUIRE(f.color.at<cv::Vec4b>(y, x) == cv::Vec4b(0, 0, 0, 0));
    }
  }
  CHECK(partial < 40);  // only the rounded caps are partly covered
}

TEST_CASE("normals are unit length and point up on top of a strand", "[render][frame]") {
  const double d = 0.006;
  const auto clip = make_clip({{-0.05, 0.0, d / 2, 0.05, 0.0, d / 2, d}});
  const Frame f = render(clip, 200, 2);
  for (int y = 97; y <= 102; ++y) {
    for (int x = 60; x < 140; ++x) {
      const auto n = normal_at(f, x, y);
      CHECK(std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) == Approx(1.0).margin(0.012));
      CHECK(std::abs(n[0]) < 0.01);  // a straight noodle along x has no x slope
    }
  }
  const auto top = normal_at(f, 100, 99);  // on the axis (rows 99/100 straddle y = 0)
  CHECK(top[2] > 0.97);
  // Towards +y (image up, smaller rows) the surface tilts towards +y.
  CHECK(normal_at(f, 100, 97)[1] > 0.5);
  CHECK(normal_at(f, 100, 102)[1] < -0.5);
  // Outside: the flat "up" normal.
  const auto out = normal_at(f, 10, 10);
  CHECK(out[2] == Approx(1.0).margin(0.01));
}

TEST_CASE("a noodle above another occludes it and darkens it near the crossing", "[render][frame]") {
  const double d = 0.004;
  // Strand 0 along x on the floor, strand 1 along y lying on top of it.
  const auto clip = make_clip({{-0.06, 0.0, d / 2, 0.06, 0.0, d / 2, d}, {0.0, -0.06, 1.5 * d, 0.0, 0.06, 1.5 * d, d}});
  np::bake::RenderSettings settings;
  settings.color_variation = 0.0;  // both strands the same albedo: only light and occlusion differ
  const Frame f = render(clip, 200, 2, settings);
  const np::render::AtlasRenderer r(clip, settings, {});
  const double scale = r.manifest().height_scale_m;
  // Centroid is (0, 0): the crossing is at the frame centre, rows/cols 98..101.
  CHECK(f.height.at<std::uint16_t>(99, 99) * scale == Approx(2.0 * d).margin(1.5e-4));  // strand 1's top
  CHECK(f.height.at<std::uint16_t>(99, 70) * scale == Approx(d).margin(1.5e-4));  // strand 0 alone
  // The crossing shows strand 1: along x through the crossing the surface is strand 1's
  // cylinder (normal tilting in x), not strand 0's (no x tilt).
  CHECK(normal_at(f, 101, 99)[0] > 0.3);
  CHECK(normal_at(f, 98, 99)[0] < -0.3);
  // Strand 0 just beside strand 1 is darker than strand 0 far away (same normal, deeper in the pile).
  const double near = luma(f, 96, 99);
  const double far = luma(f, 70, 99);
  CHECK(near < far * 0.9);
  // Without occlusion they match.
  settings.occlusion = 0.0;
  const Frame g = render(clip, 200, 2, settings);
  CHECK(luma(g, 96, 99) == Approx(luma(g, 70, 99)).margin(1.0));
}

TEST_CASE("strands get slight deterministic colour variation", "[render][frame]") {
  np::bake::RenderSettings s;
  const np::render::FrameRenderer a(s, {{0, 2, 4, 6}, {0.002f, 0.002f, 0.002f}}, 64, 1, 0.2, 1e-6);
  const np::render::FrameRenderer b(s, {{0, 2, 4, 6}, {0.002f, 0.002f, 0.002f}}, 64, 1, 0.2, 1e-6);
  CHECK(a.strand_albedo(1) == b.strand_albedo(1));
  CHECK(a.strand_albedo(0) != a.strand_albedo(1));
  for (int k = 0; k < 3; ++k) {
    for (int c = 0; c < 3; ++c) {
      CHECK(std::abs(a.strand_albedo(k)[c] / s.noodle_rgb[c] - 1.0) <= 1.5 * s.color_variation + 1e-12);
    }
  }
}

TEST_CASE("the specular highlight makes the strand's lit side brighter than its diffuse colour", "[render][frame]") {
  const double d = 0.006;
  const auto clip = make_clip({{-0.05, 0.0, d / 2, 0.05, 0.0, d / 2, d}});
  np::bake::RenderSettings s;
  const Frame with = render(clip, 200, 2, s);
  s.specular = 0.0;
  const Frame without = render(clip, 200, 2, s);
  double max_with = 0, max_without = 0;
  for (int y = 95; y <= 104; ++y) {
    max_with = std::max(max_with, luma(with, 100, y));
    max_without = std::max(max_without, luma(without, 100, y));
  }
  CHECK(max_with > max_without + 10.0);
}

TEST_CASE("a strand is lit as a round tube: the brightest sample is on its top, the flanks are darker",
          "[render][frame][shading]") {
  // 8 mm noodle along x at 1 mm per pixel: rows 96..103, its axis at row 100.0.
  const double d = 0.008;
  const auto clip = make_clip({{-0.05, 0.0, d / 2, 0.05, 0.0, d / 2, d}});
  for (double specular : {0.0, np::bake::RenderSettings{}.specular}) {
    np::bake::RenderSettings s;
    s.specular = specular;
    const Frame f = render(clip, 200, 4, s);
    int brightest = -1;
    for (int y = 96; y <= 103; ++y) {
      REQUIRE(alpha(f, 100, y) == 1.0);
      if (brightest < 0 || luma(f, 100, y) > luma(f, 100, brightest)) brightest = y;
    }
    INFO("specular " << specular << ": brightest row " << brightest);
    // Within a quarter diameter of the axis (rows 98..101 centred 1.5 mm or less from it).
    CHECK(std::abs(brightest + 0.5 - 100.0) <= 2.0);
    // Both flanks darker: the one facing the light (-y, larger rows) a little, the other much.
    CHECK(luma(f, 100, 103) < 0.9 * luma(f, 100, brightest));
    CHECK(luma(f, 100, 96) < 0.6 * luma(f, 100, brightest));
  }
}

TEST_CASE("the highlight runs along the strand, and is strongest where the strand lies across the light",
          "[render][frame][shading]") {
  const double d = 0.006;
  np::bake::RenderSettings s;
  auto off = s;
  off.specular = 0.0;
  // A diagonal strand (world direction (1, 1), image direction (1, -1)): the highlight is a line.
  const auto diag = make_clip({{-0.04, -0.04, d / 2, 0.04, 0.04, d / 2, d}});
  const auto ext = highlight_extents(render(diag, 200, 4, s), render(diag, 200, 4, off), std::sqrt(0.5), -std::sqrt(0.5));
  INFO("along " << ext[0] << " px, across " << ext[1] << " px");
  CHECK(ext[0] > 100.0);  // most of the 113 mm strand
  CHECK(ext[1] < 4.5);    // less than the 6 px tube (a diagonal line of pixels spans ~2.4 px across)
  // Kajiya-Kay: the light comes from azimuth (-0.4, -0.5); a strand across it shines, one along
  // it (T.L = 0.53) keeps 0.85^20 of the cone term.
  auto peak = [&](const np::clip::Clip& clip) {
    const Frame a = render(clip, 200, 4, s), b = render(clip, 200, 4, off);
    double p = 0.0;
    for (int y = 0; y < 200; ++y) {
      for (int x = 0; x < 200; ++x) p = std::max(p, luma(a, x, y) - luma(b, x, y));
    }
    return p;
  };
  const double across = peak(make_clip({{-0.05, 0.04, d / 2, 0.05, -0.04, d / 2, d}}));
  const double along = peak(make_clip({{-0.04, -0.05, d / 2, 0.04, 0.05, d / 2, d}}));
  INFO("highlight across the light " << across << ", along it " << along);
  CHECK(across > 25.0);
  CHECK(along < 0.4 * across);
}

TEST_CASE("strands lying under others and on the floor read darker than the top layer", "[render][frame][occlusion]") {
  // Five 4 mm strands along x on top (axes 0.8 D up), four on the floor in the gaps between them.
  const double d = 0.004, r = d / 2;
  std::vector<Strand> strands;
  for (int k = -2; k <= 2; ++k) strands.push_back({-0.06, k * 2.2 * d, r + 0.8 * d, 0.06, k * 2.2 * d, r + 0.8 * d, d});
  for (int k = -2; k <= 1; ++k) strands.push_back({-0.06, (k + 0.5) * 2.2 * d, r, 0.06, (k + 0.5) * 2.2 * d, r, d});
  const auto clip = make_clip(strands);
  np::bake::RenderSettings s;
  s.color_variation = 0.0;  // one albedo: only light and burial differ
  const Frame f = render(clip, 200, 4, s);
  double top = 0.0, bottom = 0.0;
  for (int y = 80; y <= 120; ++y) {
    if (alpha(f, 100, y) < 1.0) continue;
    const double h = height_m(f, clip, 100, y);
    if (h > 1.7 * d) top = std::max(top, luma(f, 100, y));          // near a top strand's crest (1.8 D)
    if (h > 0.9 * d && h < 1.1 * d) bottom = std::max(bottom, luma(f, 100, y));  // a floor strand's crest
  }
  INFO("top layer " << top << ", floor layer " << bottom);
  REQUIRE(top > 0.0);
  REQUIRE(bottom > 0.0);
  CHECK(bottom < 0.85 * top);  // 0.78 measured: 0.59 in linear light
  s.occlusion = 0.0;
  const Frame g = render(clip, 200, 4, s);
  double bottom_lit = 0.0;
  for (int y = 80; y <= 120; ++y) {
    const double h = height_m(g, clip, 100, y);
    if (alpha(g, 100, y) == 1.0 && h > 0.9 * d && h < 1.1 * d) bottom_lit = std::max(bottom_lit, luma(g, 100, y));
  }
  CHECK(bottom_lit > bottom + 15.0);  // the burial, not the light, darkens them
}

TEST_CASE("the height page holds the strand's height in partly covered pixels too", "[render][frame][height]") {
  // Two 4 mm strands; the frame centre (their centroid) is 20.15 mm under the first one, so its
  // edges fall at rows 77.85 and 81.85: rows 77 and 81 are partly covered.
  const double d = 0.004;
  const auto clip = make_clip({{-0.05, 0.0003, d / 2, 0.05, 0.0003, d / 2, d}, {-0.05, -0.04, d / 2, 0.05, -0.04, d / 2, d}});
  const Frame f = render(clip, 200, 4);
  int partial = 0;
  for (int y = 70; y <= 90; ++y) {
    const double a = alpha(f, 100, y);
    if (a == 0.0) {
      CHECK(f.height.at<std::uint16_t>(y, 100) == 0);
      continue;
    }
    if (a < 1.0) ++partial;
    // The covered samples' mean lies on the tube's upper half: at least the axis height r.
    INFO("row " << y << " alpha " << a);
    CHECK(height_m(f, clip, 100, y) >= d / 2 - 1e-6);
  }
  CHECK(partial == 2);
}
