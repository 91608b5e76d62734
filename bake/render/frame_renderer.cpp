#include "bake/render/frame_renderer.hpp"

#include <algorithm>
#include <cmath>

#include "bake/render/pile_occlusion.hpp"

namespace np::render {
namespace {

constexpr int kLutSize = 4096;

double srgb_encode(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

}  // namespace

std::array<double, 2> strand_jitter(int strand) {
  const std::uint64_t h = splitmix64(static_cast<std::uint64_t>(strand) * 2654435761ull + 12345u);
  const double a = static_cast<double>(h >> 40) / static_cast<double>(1ull << 24);
  const double b = static_cast<double>((h >> 16) & 0xFFFFFFull) / static_cast<double>(1ull << 24);
  return {2.0 * a - 1.0, 2.0 * b - 1.0};
}

FrameRenderer::FrameRenderer(const bake::RenderSettings& settings, StrandTopology topology, int frame_size_px,
                             int supersample, double extent_m, double height_scale_m)
    : settings_(settings),
      topology_(std::move(topology)),
      frame_size_px_(frame_size_px),
      supersample_(supersample),
      extent_m_(extent_m),
      height_scale_m_(height_scale_m),
      shader_(settings) {
  const std::size_t strands = topology_.diameter_m.size();
  double sum = 0.0;
  for (float d : topology_.diameter_m) sum += d;
  mean_diameter_m_ = strands > 0 ? sum / static_cast<double>(strands) : 0.002;
  albedo_.resize(strands);
  for (std::size_t s = 0; s < strands; ++s) {
    // Brightness jitter, plus a smaller warm/cool tint, both deterministic in the strand index.
    const auto j = strand_jitter(static_cast<int>(s));
    const double v = settings_.color_variation;
    const double bright = 1.0 + v * j[0];
    const double tint = 0.4 * v * j[1];
    albedo_[s] = {std::clamp(settings_.noodle_rgb[0] * bright * (1.0 + tint), 0.0, 1.0),
                  std::clamp(settings_.noodle_rgb[1] * bright, 0.0, 1.0),
                  std::clamp(settings_.noodle_rgb[2] * bright * (1.0 - tint), 0.0, 1.0)};
  }
  srgb_lut_.resize(kLutSize);
  for (int i = 0; i < kLutSize; ++i) {
    srgb_lut_[static_cast<std::size_t>(i)] =
        static_cast<std::uint8_t>(std::lround(255.0 * srgb_encode(static_cast<double>(i) / (kLutSize - 1))));
  }
}

void FrameRenderer::prepare(RenderScratch& s) const {
  const int n = frame_size_px_ * supersample_;
  if (s.samples.size != n) s.samples.resize(n);
  for (cv::Mat* m : {&s.height_ss, &s.near_ss, &s.wide_ss, &s.sun_ss, &s.tmp_ss}) m->create(n, n, CV_32F);
  s.rgb.resize(static_cast<std::size_t>(n) * static_cast<std::size_t>(n) * 3);
}

void FrameRenderer::rasterize_and_shade(const float* positions, double cx, double cy, RenderScratch& s) const {
  prepare(s);
  const FrameView view{frame_size_px_ * supersample_, extent_m_, cx, cy};
  s.samples.clear();
  const int strands = static_cast<int>(topology_.diameter_m.size());
  for (int k = 0; k < strands; ++k) {
    const double r = 0.5 * topology_.diameter_m[static_cast<std::size_t>(k)];
    const int begin = topology_.strand_offsets[static_cast<std::size_t>(k)];
    const int end = topology_.strand_offsets[static_cast<std::size_t>(k) + 1];
    for (int i = begin; i + 1 < end; ++i) {
      const float* a = positions + 3 * static_cast<std::ptrdiff_t>(i);
      const float* b = a + 3;
      draw_capsule(view, {a[0], a[1], a[2]}, {b[0], b[1], b[2]}, r, k, s.samples);
    }
    if (end - begin == 1) {  // a single mass: draw it as a sphere
      const float* a = positions + 3 * static_cast<std::ptrdiff_t>(begin);
      draw_capsule(view, {a[0], a[1], a[2]}, {a[0], a[1], a[2]}, r, k, s.samples);
    }
  }
  occlusion(s);
  shade(s);
}

void FrameRenderer::occlusion(RenderScratch& s) const {
  const int n = s.samples.size;
  for (int j = 0; j < n; ++j) {
    float* h = s.height_ss.ptr<float>(j);
    const float* z = &s.samples.top_z[static_cast<std::size_t>(j) * static_cast<std::size_t>(n)];
    for (int i = 0; i < n; ++i) h[i] = z[i] == kEmptyZ ? 0.0f : std::max(z[i], 0.0f);
  }
  const double sample_m = extent_m_ / n;
  const double d = mean_diameter_m_;
  pile_top(s.height_ss, 1.5 * d, 2.5 * d, sample_m, s.tmp_ss, s.near_ss);
  pile_top(s.height_ss, 4.0 * d, 8.0 * d, sample_m, s.tmp_ss, s.wide_ss);
  sun_visibility(s.height_ss, shader_.light(), d, sample_m, s.sun_ss);
}

void FrameRenderer::shade(RenderScratch& s) const {
  const int n = s.samples.size;
  const double inv_d = 1.0 / std::max(mean_diameter_m_, 1e-6);
  const SampleBuffers& b = s.samples;
  for (int j = 0; j < n; ++j) {
    const float* near = s.near_ss.ptr<float>(j);
    const float* wide = s.wide_ss.ptr<float>(j);
    const float* h = s.height_ss.ptr<float>(j);
    const float* sun = s.sun_ss.ptr<float>(j);
    for (int i = 0; i < n; ++i) {
      const std::size_t k = static_cast<std::size_t>(j) * static_cast<std::size_t>(n) + static_cast<std::size_t>(i);
      float* out = &s.rgb[3 * k];
      const std::int32_t strand = b.strand[k];
      if (strand < 0) {
        out[0] = out[1] = out[2] = 0.0f;
        continue;
      }
      SurfacePoint p;
      p.n = {b.nx[k], b.ny[k], b.nz[k]};
      p.t = {b.tx[k], b.ty[k], b.tz[k]};
      p.ao = burial_ao((near[i] - h[i]) * inv_d, (wide[i] - h[i]) * inv_d, settings_.occlusion);
      p.sun = sun[i];
      const Rgb c = shader_.shade(p, albedo_[static_cast<std::size_t>(strand)]);
      for (int ch = 0; ch < 3; ++ch) out[ch] = static_cast<float>(c[static_cast<std::size_t>(ch)]);
    }
  }
}

void FrameRenderer::resolve(RenderScratch& s, const FrameTarget& t) const {
  const int ss = supersample_;
  const int n = s.samples.size;
  const double inv_samples = 1.0 / (ss * ss);
  const double inv_scale = 1.0 / height_scale_m_;
  cv::Mat color_img = t.color;  // headers: writing through them writes the target's pixels
  cv::Mat normal_img = t.normal;
  cv::Mat height_img = t.height;
  for (int y = 0; y < frame_size_px_; ++y) {
    auto* color = color_img.ptr<cv::Vec4b>(y);
    auto* normal = normal_img.ptr<cv::Vec3b>(y);
    auto* height = height_img.ptr<std::uint16_t>(y);
    for (int x = 0; x < frame_size_px_; ++x) {
      int covered = 0;
      double r = 0.0, g = 0.0, b = 0.0, nx = 0.0, ny = 0.0, nz = 0.0, hsum = 0.0;
      for (int dy = 0; dy < ss; ++dy) {
        const std::size_t row = static_cast<std::size_t>(y * ss + dy) * static_cast<std::size_t>(n);
        for (int dx = 0; dx < ss; ++dx) {
          const std::size_t k = row + static_cast<std::size_t>(x * ss + dx);
          if (s.samples.strand[k] < 0) continue;
          ++covered;
          r += s.rgb[3 * k];
          g += s.rgb[3 * k + 1];
          b += s.rgb[3 * k + 2];
          nx += s.samples.nx[k];
          ny += s.samples.ny[k];
          nz += s.samples.nz[k];
          hsum += std::max(0.0f, s.samples.top_z[k]);
        }
      }
      if (covered == 0) {
        color[x] = cv::Vec4b(0, 0, 0, 0);
        normal[x] = cv::Vec3b(255, 128, 128);  // (0, 0, 1)
        height[x] = 0;
        continue;
      }
      auto lut = [&](double c) {
        const int i = static_cast<int>(std::lround(std::clamp(c / covered, 0.0, 1.0) * (kLutSize - 1)));
        return srgb_lut_[static_cast<std::size_t>(i)];
      };
      const auto alpha = static_cast<std::uint8_t>(std::lround(255.0 * covered * inv_samples));
      color[x] = cv::Vec4b(lut(b), lut(g), lut(r), alpha);
      const double len = std::sqrt(nx * nx + ny * ny + nz * nz);
      auto enc = [&](double c) {
        return static_cast<std::uint8_t>(std::lround(std::clamp((c / len + 1.0) * 127.5, 0.0, 255.0)));
      };
      normal[x] = len > 0.0 ? cv::Vec3b(enc(nz), enc(ny), enc(nx)) : cv::Vec3b(255, 128, 128);
      // Mean over the covered samples, not the pixel's area: an edge pixel must not sink towards the floor.
      const double units = std::lround(hsum / covered * inv_scale);
      height[x] = static_cast<std::uint16_t>(std::clamp(units, 0.0, 65535.0));
    }
  }
}

void FrameRenderer::render(const float* positions, double cx, double cy, RenderScratch& s,
                           const FrameTarget& target) const {
  rasterize_and_shade(positions, cx, cy, s);
  resolve(s, target);
}

}  // namespace np::render
