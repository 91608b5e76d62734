/// \file spill.cpp
/// B6: spilling over the rim (thesis §2.4, fig. 2.8). Boundary A is the rim seen in the tilted
/// frame, boundary B the rim in the direction a tool pushes; both allow a pile of slope θ (the
/// angle of repose) to stand above the rim's height inside the pan. Volume above the boundary
/// leaves the heightfield, is added to the spilled total and becomes free-fall particles.

#include <algorithm>
#include <cmath>
#include <numbers>

#include "player/model/stages.hpp"

namespace np::food::detail {

namespace {

/// Distance from p (inside the circle of radius r) to the circle along unit direction d.
double ray_to_rim(const Eigen::Vector2d& p, const Eigen::Vector2d& d, double r) {
  const double pd = p.dot(d);
  return -pd + std::sqrt(std::max(0.0, pd * pd + r * r - p.squaredNorm()));
}

void emit(const Model& model, State& state, int cell, double top_m, const Eigen::Vector2d& out_dir) {
  const SpillConfig& sc = model.config.spill;
  while (state.spill_carry_m3 >= sc.particle_volume_m3) {
    state.spill_carry_m3 -= sc.particle_volume_m3;
    if (static_cast<int>(state.free_particles.size()) >= sc.max_free_particles) {
      state.spill_carry_m3 = 0.0;  // pool full: the volume is counted as spilled, just not drawn
      return;
    }
    const Eigen::Vector2d& m = model.position_m[cell];
    FreeParticle p;
    p.position_m = Eigen::Vector3f(static_cast<float>(m.x()), static_cast<float>(m.y()), static_cast<float>(top_m));
    const Eigen::Vector2d v = sc.spill_speed_m_s * out_dir;
    p.velocity_m_s = Eigen::Vector3f(static_cast<float>(v.x()), static_cast<float>(v.y()), 0.0f);
    p.age_s = 0.0f;
    state.free_particles.push_back(p);  // within the reserved capacity: no allocation
  }
}

void advance_free_particles(const Model& model, State& state, const Eigen::Vector3d& g_pan, double dt_s) {
  const Eigen::Vector3f g = g_pan.cast<float>();
  const auto dt = static_cast<float>(dt_s);
  const auto life = static_cast<float>(model.config.spill.free_particle_lifetime_s);
  auto& ps = state.free_particles;
  for (std::size_t k = 0; k < ps.size();) {
    FreeParticle& p = ps[k];
    p.velocity_m_s += dt * g;  // gravity only
    p.position_m += dt * p.velocity_m_s;
    p.age_s += dt;
    if (p.age_s > life || p.position_m.z() < -1.0f) {
      p = ps.back();
      ps.pop_back();
    } else {
      ++k;
    }
  }
}

}  // namespace

double spill(const Model& model, State& state, Scratch& scratch, const Force& force, const ToolResult& tool,
             double dt_s) {
  const ModelConfig& cfg = model.config;
  const double r = cfg.pan.radius_m;
  const double rim = cfg.pan.wall_height_m;
  const double theta = cfg.spill.angle_of_repose_deg * (std::numbers::pi / 180.0);
  const double tan_theta = std::tan(theta);
  const double min_angle = -80.0 * std::numbers::pi / 180.0;
  const bool tilted = force.downhill.squaredNorm() > 0.0;
  // Every path's angle θ - α_path is at least θ - α, and every path is at least the distance to
  // the nearest wall, so while θ >= α a cell below rim + d_near tan(θ - α) cannot spill: only the
  // few cells above that bound need their boundary (tan per cell is the expensive part).
  const double worst = std::max(min_angle, theta - force.tilt_rad);
  const double tan_worst = std::tan(worst);
  const bool bound_holds = worst >= 0.0;
  auto& boundary = scratch.boundary_m;
  double spilled = 0.0;
  const auto n = state.height_m.size();
  for (std::size_t c = 0; c < n; ++c) {
    const double f = state.height_m[c];
    const double d_near = model.rim_distance_m[c];
    if (bound_holds && f <= rim + d_near * tan_worst) {
      boundary[c] = rim + d_near * tan_worst;  // a lower bound, enough for drawing and stats
      continue;
    }
    const Eigen::Vector2d& m = model.position_m[c];
    // A: food at a cell can leave over the rim where the path is shortest (the nearest wall) or
    // where the tilt lowers it (the downhill rim). Along a path of length d it stands up to
    // rim + d tan(θ - α_path), α_path being the tilt's slope along the path (the rim seen in the
    // tilted frame). Level, both reduce to rim + d_near tan θ, so the boundary is continuous in
    // the tilt.
    const double radius = m.norm();
    const double radial_tilt = tilted && radius > 0.0 ? force.tilt_rad * (m / radius).dot(force.downhill) : 0.0;
    double b = rim + d_near * std::tan(std::max(min_angle, theta - radial_tilt));
    if (tilted) b = std::min(b, rim + ray_to_rim(m, force.downhill, r) * tan_worst);
    if (tool.pushing) b = std::min(b, rim + ray_to_rim(m, tool.push_dir, r) * tan_theta);  // B: the push direction
    b = std::max(0.0, b);
    boundary[c] = b;
    const double excess = f - b;
    if (!(excess > 0.0)) continue;
    state.height_m[c] = b;
    const double v = model.area_m2[c] * excess;
    spilled += v;
    state.spill_carry_m3 += v;
    const Eigen::Vector2d dir = tool.pushing ? tool.push_dir
                                : tilted     ? force.downhill
                                : radius > 0.0 ? Eigen::Vector2d(m / radius)
                                               : Eigen::Vector2d(1.0, 0.0);
    emit(model, state, static_cast<int>(c), b + 0.5 * excess, dir);
  }
  advance_free_particles(model, state, force.gravity_pan, dt_s);
  return spilled;
}

void draw_existence_particles(const Model& model, State& state) {
  // Each slot picks a cell at random and is shown with probability f / f_ref (B6), jittered
  // within the cell; shown particles are packed at the front.
  const int n = model.cell_count();
  const double h = model.cell_size_m;
  const double inv_ref = 1.0 / model.config.spill.existence_reference_height_m;
  int shown = 0;
  // One 64-bit draw per slot: 20 bits pick the cell (multiply-shift), 16 bits the chance, 14 + 14
  // bits the jitter. Written unconditionally and kept by advancing `shown`, so a random
  // visibility costs no branch.
  const auto n64 = static_cast<std::uint64_t>(n);
  const std::size_t slots = n > 0 ? state.existence_m.size() : 0;
  const std::uint64_t base = state.rng;
  state.rng += slots * kRngGamma;  // the same stream as `slots` calls of rng_next
  for (std::size_t k = 0; k < slots; ++k) {
    const std::uint64_t r = rng_mix(base + (k + 1) * kRngGamma);
    const int c = static_cast<int>((((r >> 44) & 0xFFFFFull) * n64) >> 20);
    const double u = static_cast<double>((r >> 28) & 0xFFFFull) * 0x1.0p-16;
    const double jx = static_cast<double>((r >> 14) & 0x3FFFull) * 0x1.0p-14 - 0.5;
    const double jy = static_cast<double>(r & 0x3FFFull) * 0x1.0p-14 - 0.5;
    const double f = state.height_m[c];
    const Eigen::Vector2d& m = model.position_m[c];
    state.existence_m[shown] = Eigen::Vector3f(static_cast<float>(m.x() + jx * h), static_cast<float>(m.y() + jy * h),
                                               static_cast<float>(f));
    shown += (u < f * inv_ref) ? 1 : 0;
  }
  state.existence_visible = shown;
}

}  // namespace np::food::detail
