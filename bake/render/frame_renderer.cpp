#include "bake/render/frame_renderer.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace np::render {
namespace {

constexpr int kLutSize = 4096;

std::array<double, 3> normalized(const std::array<double, 3>& v) {
  const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return {v[0] / n, v[1] / n, v[2] / n};
}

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

/// Odd kernel side covering about `m` metres at `sample_m` per sample (at least 3).
int kernel_px(double m, double sample_m) {
  const int k = 2 * static_cast<int>(std::lround(0.5 * m / sample_m)) + 1;
  return std::max(3, k);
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
      height_scale_m_(height_scale_m) {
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
  light_ = normalized(settings_.light_dir);
  half_ = normalized({light_[0], light_[1], light_[2] + 1.0});
  srgb_lut_.resize(kLutSize);
  for (int i = 0; i < kLutSize; ++i) {
    srgb_lut_[static_cast<std::size_t>(i)] =
        static_cast<std::uint8_t>(std::lround(255.0 * srgb_encode(static_cast<double>(i) / (kLutSize - 1))));
  }
}

void FrameRenderer::prepare(RenderScratch& s) const {
  const int n = frame_size_px_ * supersample_;
  if (s.samples.size != n) s.samples.resize(n);
  s.height_ss.create(n, n, CV_32F);
  s.pile_ss.create(n, n, CV_32F);
  s.tmp_ss.create(n, n, CV_32F);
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
  // Local pile top: max over about one diameter around, then smoothed over about two, so a strand
  // darkens gradually towards where another passes over it.
  const double sample_m = extent_m_ / n;
  const int dk = kernel_px(1.5 * mean_diameter_m_, sample_m);
  const int bk = kernel_px(2.5 * mean_diameter_m_, sample_m);
  cv::dilate(s.height_ss, s.tmp_ss, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(dk, dk)));
  cv::blur(s.tmp_ss, s.pile_ss, cv::Size(bk, bk), cv::Point(-1, -1), cv::BORDER_REPLICATE);
}

void FrameRenderer::shade(RenderScratch& s) const {
  const int n = s.samples.size;
  const double inv_depth = 1.0 / std::max(mean_diameter_m_, 1e-6);
  const auto& st = settings_;
  for (int j = 0; j < n; ++j) {
    const float* pile = s.pile_ss.ptr<float>(j);
    const float* h = s.height_ss.ptr<float>(j);
    for (int i = 0; i < n; ++i) {
      const std::size_t k = static_cast<std::size_t>(j) * static_cast<std::size_t>(n) + static_cast<std::size_t>(i);
      float* out = &s.rgb[3 * k];
      const std::int32_t strand = s.samples.strand[k];
      if (strand < 0) {
        out[0] = out[1] = out[2] = 0.0f;
        continue;
      }
      const double nx = s.samples.nx[k];
      const double ny = s.samples.ny[k];
      const double nz = s.samples.nz[k];
      const double under = std::clamp((pile[i] - h[i]) * inv_depth, 0.0, 1.0);
      const double ao = 1.0 - st.occlusion * under;
      const double ndl = std::max(0.0, nx * light_[0] + ny * light_[1] + nz * light_[2]);
      const double ndh = std::max(0.0, nx * half_[0] + ny * half_[1] + nz * half_[2]);
      const double spec = ndl > 0.0 ? st.specular * std::pow(ndh, st.shininess) : 0.0;
      const double lit = (st.ambient + st.diffuse * ndl) * ao;
      const auto& a = albedo_[static_cast<std::size_t>(strand)];
      const double spec_ao = spec * ao * ao;  // highlights fade faster than diffuse in the pile
      out[0] = static_cast<float>(a[0] * lit + spec_ao);
      out[1] = static_cast<float>(a[1] * lit + spec_ao);
      out[2] = static_cast<float>(a[2] * lit + spec_ao);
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
      const double units = std::lround(hsum * inv_samples * inv_scale);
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
