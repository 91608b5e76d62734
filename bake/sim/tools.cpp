// Tools (SPEC A5): chopsticks standing on the pan floor and moving over it along scripted paths.
// The axis foot in the pan's frame is State::tool (z = 0); the random walk keeps its heading in
// State::tool_aux(0, t). A moving pan carries its tools (a stir follows the pan): the contact code
// sees the world feet and axes of Scratch (tool_foot, tool_axis), vertical for a pan at rest.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "bake/sim/rng.hpp"
#include "bake/sim/step_phases.hpp"

namespace np::sim {
namespace {

constexpr double kTwoPi = 2.0 * std::numbers::pi;

Eigen::Vector2d keyframe_position(const ToolSpec& t, double time) {
  const auto& k = t.keyframes;
  if (k.empty()) return {t.center_x_m, t.center_y_m};
  if (time <= k.front().t_s) return {k.front().x_m, k.front().y_m};
  if (time >= k.back().t_s) return {k.back().x_m, k.back().y_m};
  auto it = std::upper_bound(k.begin(), k.end(), time, [](double v, const Keyframe& f) { return v < f.t_s; });
  const Keyframe& b = *it;
  const Keyframe& a = *(it - 1);
  const double span = b.t_s - a.t_s;
  const double u = span > 0.0 ? (time - a.t_s) / span : 1.0;
  return {a.x_m + u * (b.x_m - a.x_m), a.y_m + u * (b.y_m - a.y_m)};
}

// Scripted (stateless) paths at time `time`.
Eigen::Vector2d scripted_position(const ToolSpec& t, double time) {
  const Eigen::Vector2d c(t.center_x_m, t.center_y_m);
  const double phi = t.period_s > 0.0 ? kTwoPi * time / t.period_s : 0.0;
  switch (t.path) {
    case PathKind::kCircle:
      return c + t.radius_path_m * Eigen::Vector2d(std::cos(phi), std::sin(phi));
    case PathKind::kFigure8:  // a Lissajous 1:2 figure-eight through the centre
      return c + t.radius_path_m * Eigen::Vector2d(std::sin(phi), 0.5 * std::sin(2.0 * phi));
    case PathKind::kKeyframes:
      return keyframe_position(t, time);
    case PathKind::kRandomWalk:
      break;
  }
  return c;
}

// Keeps the chopstick inside the pan wall.
Eigen::Vector2d inside_pan(const Model& m, const ToolSpec& t, Eigen::Vector2d p) {
  const double lim = std::max(m.spec.pan.radius_m - t.radius_m, 0.0);
  const double r = p.norm();
  if (r > lim && r > 0.0) p *= lim / r;
  return p;
}

}  // namespace

void initial_tools(const Model& m, State& st) {
  Rng rng(st.rng);
  for (int k = 0; k < m.tools; ++k) {
    const ToolSpec& t = m.spec.tools[uz(k)];
    const Eigen::Vector2d p = inside_pan(m, t, scripted_position(t, 0.0));
    st.tool.col(k) = Eigen::Vector3d(p.x(), p.y(), 0.0);
    st.tool_aux.col(k).setZero();
    if (t.path == PathKind::kRandomWalk) st.tool_aux(0, k) = rng.uniform(0.0, kTwoPi);
  }
}

void advance_tools(const Model& m, State& st, Scratch::Impl& w, double t_end_s) {
  if (m.tools == 0) return;
  if (w.pan_still) {
    w.tool_prev = st.tool;
    move_tools(m, st, t_end_s);
    w.tool_foot = st.tool;
    w.tool_axis_prev.colwise() = Eigen::Vector3d::UnitZ();
    w.tool_axis.colwise() = Eigen::Vector3d::UnitZ();
    return;
  }
  // The feet at the substep's start are where the pan's pose then put them, so the tool's
  // velocity in the contacts is the path's plus the pan's.
  for (int k = 0; k < m.tools; ++k) w.tool_prev.col(k) = w.pan_prev.to_world(st.tool.col(k));
  move_tools(m, st, t_end_s);
  for (int k = 0; k < m.tools; ++k) w.tool_foot.col(k) = w.pan_now.to_world(st.tool.col(k));
  w.tool_axis_prev.colwise() = w.pan_prev.R.col(2);
  w.tool_axis.colwise() = w.pan_now.R.col(2);
}

void move_tools(const Model& m, State& st, double t_end_s) {
  const double h = m.h_s;
  for (int k = 0; k < m.tools; ++k) {
    const ToolSpec& t = m.spec.tools[uz(k)];
    Eigen::Vector2d p;
    if (t.path == PathKind::kRandomWalk) {
      // Heading diffuses at turn_rate rad/sqrt(s); the walk turns back at radius_path_m.
      Rng rng(st.rng);
      double heading = st.tool_aux(0, k) + t.turn_rate * std::sqrt(h) * rng.normal();
      const Eigen::Vector2d c(t.center_x_m, t.center_y_m);
      p = st.tool.col(k).head<2>() + t.speed_m_s * h * Eigen::Vector2d(std::cos(heading), std::sin(heading));
      const Eigen::Vector2d rel = p - c;
      const double r = rel.norm();
      if (r > t.radius_path_m && r > 0.0) {
        p = c + rel * (t.radius_path_m / r);
        heading = std::atan2(-rel.y(), -rel.x()) + rng.uniform(-1.0, 1.0);
      }
      // Chopsticks are solid: a walk never closes on another tool to less than five noodle
      // diameters between their surfaces; it stays put this substep and turns away. Noodles
      // caught in a narrow gap between two infinite-mass tools closing on each other can only
      // be crushed.
      const Eigen::Vector2d here = st.tool.col(k).head<2>();
      for (int j = 0; j < m.tools; ++j) {
        if (j == k) continue;
        const Eigen::Vector2d other = st.tool.col(j).head<2>();
        const double room = t.radius_m + m.spec.tools[uz(j)].radius_m + 5.0 * m.contact_distance_m;
        const double d_new = (p - other).norm();
        if (d_new < room && d_new < (here - other).norm()) {
          p = here;
          const Eigen::Vector2d away = here - other;
          heading = std::atan2(away.y(), away.x()) + rng.uniform(-1.0, 1.0);
          break;
        }
      }
      st.tool_aux(0, k) = std::remainder(heading, kTwoPi);
    } else {
      p = scripted_position(t, t_end_s);
    }
    p = inside_pan(m, t, p);
    st.tool.col(k) = Eigen::Vector3d(p.x(), p.y(), 0.0);
  }
}

namespace {

// Grows `box` (lo xyz, hi xyz) by the world points of a tool standing at pan-frame foot `p` (any
// point of the square p +- r) with the pan at `pose`: foot and top of the square's corners.
void grow_tool_box(std::array<double, 6>& box, const PanPose& pose, const Eigen::Vector2d& p, double r, double height) {
  for (int corner = 0; corner < 4; ++corner) {
    const Eigen::Vector2d q = p + r * Eigen::Vector2d(corner & 1 ? 1.0 : -1.0, corner & 2 ? 1.0 : -1.0);
    for (const double z : {0.0, height}) {
      const Eigen::Vector3d x = pose.to_world(Eigen::Vector3d(q.x(), q.y(), z));
      for (int a = 0; a < 3; ++a) {
        box[uz(a)] = std::min(box[uz(a)], x[a]);
        box[uz(a) + 3] = std::max(box[uz(a) + 3], x[a]);
      }
    }
  }
}

}  // namespace

void tool_sweeps(const Model& m, const State& st, Scratch::Impl& w) {
  // Where each tool's axis can be at the substep boundaries of the coming step, as a world box: a
  // random walk moves speed * h per substep (its clamps are projections, which never move a
  // point farther), a scripted path is evaluated at the substep ends; a moving pan carries both.
  const double t0 = static_cast<double>(st.step) * m.substeps * m.h_s;
  for (int k = 0; k < m.tools; ++k) {
    const ToolSpec& t = m.spec.tools[uz(k)];
    constexpr double kInf = std::numeric_limits<double>::infinity();
    std::array<double, 6> box{kInf, kInf, kInf, -kInf, -kInf, -kInf};
    const Eigen::Vector2d p0 = st.tool.col(k).head<2>();
    const bool walk = t.path == PathKind::kRandomWalk;
    const double r = walk ? t.speed_m_s * m.dt_s : 0.0;
    grow_tool_box(box, pan_pose(m, t0), p0, r, t.height_m);
    for (int j = 0; j < m.substeps; ++j) {
      const double t_end = (static_cast<double>(st.step) * m.substeps + j + 1) * m.h_s;
      const Eigen::Vector2d p = walk ? p0 : inside_pan(m, t, scripted_position(t, t_end));
      grow_tool_box(box, pan_pose(m, t_end), p, r, t.height_m);
    }
    w.tool_sweep[uz(k)] = box;
  }
}

ToolApproach closest_tool_approach(const Model& m, std::int64_t frames) {
  ToolApproach out;
  if (m.tools < 2) return out;
  // The tools' paths do not depend on the noodles: from the initial state's tools and RNG, the
  // same moves step() makes, substep by substep. Only random walks draw from the RNG, after the
  // placement: without one the noodles need not be placed.
  bool walks = false;
  for (const ToolSpec& t : m.spec.tools) walks = walks || t.path == PathKind::kRandomWalk;
  State st;
  if (walks) {
    st = initial_state(m);
  } else {
    st.tool = Eigen::Matrix3Xd::Zero(3, m.tools);
    st.tool_aux = Eigen::Matrix3Xd::Zero(3, m.tools);
    initial_tools(m, st);
  }
  // Every substep a bake makes: `frames` frames, the first the initial state.
  const std::int64_t substeps = std::max<std::int64_t>(frames - 1, 0) * m.steps_per_frame * m.substeps;
  for (std::int64_t k = 0; k <= substeps; ++k) {
    if (k > 0) move_tools(m, st, static_cast<double>(k) * m.h_s);
    for (int a = 0; a < m.tools; ++a)
      for (int b = a + 1; b < m.tools; ++b) {
        const double gap = (st.tool.col(a) - st.tool.col(b)).head<2>().norm() - m.spec.tools[uz(a)].radius_m -
                           m.spec.tools[uz(b)].radius_m;
        if (gap < out.gap_m) out = {gap, static_cast<double>(k) * m.h_s, a, b};
      }
  }
  return out;
}

}  // namespace np::sim
