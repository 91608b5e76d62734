#include "bake/render/strand_shading.hpp"

#include <algorithm>
#include <cmath>

namespace np::render {
namespace {

/// Share of the hidden sky that comes back bounced off the surrounding noodles.
constexpr double kBounce = 0.15;

double dot(const Dir3& a, const Dir3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

Dir3 normalized(const Dir3& v) {
  const double n = std::sqrt(dot(v, v));
  return {v[0] / n, v[1] / n, v[2] / n};
}

}  // namespace

StrandShader::StrandShader(const bake::RenderSettings& settings)
    : settings_(settings),
      light_(normalized(settings.light_dir)),
      half_(normalized({light_[0], light_[1], light_[2] + 1.0})) {}

double StrandShader::highlight(const Dir3& n, const Dir3& t) const {
  const double tt = dot(t, t);
  if (tt < 0.25) return settings_.specular * std::pow(std::max(0.0, dot(n, half_)), settings_.tube_shininess);
  const double tl = dot(t, light_);
  const double tv = t[2];  // the viewer looks down from +z
  const double along = std::sqrt(std::max(0.0, 1.0 - tl * tl)) * std::sqrt(std::max(0.0, 1.0 - tv * tv)) - tl * tv;
  const double th = dot(t, half_);
  const Dir3 hp{half_[0] - th * t[0], half_[1] - th * t[1], half_[2] - th * t[2]};
  const double hp_len = std::sqrt(dot(hp, hp));
  if (along <= 0.0 || hp_len <= 1e-9) return 0.0;
  const double across = dot(n, hp) / hp_len;
  if (across <= 0.0) return 0.0;  // the half of the tube turned away from H
  return settings_.specular * std::pow(along, settings_.shininess) * std::pow(across, settings_.tube_shininess);
}

Rgb StrandShader::shade(const SurfacePoint& p, const Rgb& albedo) const {
  const auto& st = settings_;
  const double ndl = std::max(0.0, dot(p.n, light_));
  const double sky = 0.5 * (1.0 + p.n[2]);
  // Direct light is dimmed by burial half as much as the sky is: it reaches crevices at an angle.
  const double direct_ao = 0.5 * (1.0 + p.ao);
  const double lit = st.ambient * sky * p.ao + st.diffuse * ndl * p.sun * direct_ao;
  // What the pile hides of the sky it returns as light bounced off other noodles, tinted by them.
  const double bounce = kBounce * st.ambient * (1.0 - p.ao);
  const double spec = highlight(p.n, p.t) * p.sun * p.ao;
  Rgb c{};
  for (std::size_t i = 0; i < 3; ++i) c[i] = albedo[i] * (lit + bounce * albedo[i]) + spec;
  return c;
}

}  // namespace np::render
