/// \file collapse.cpp
/// B7: a steep pile with no force acting collapses (thesis §2.5, fig. 2.9).
///
/// The thesis finds where a collapse starts, how far it reaches, builds a cone of slope θ (the
/// stable pile) over that region and moves material with add + volume-conserving deformation
/// surfaces until the pile is no steeper than θ. We reach the same stable shape by relaxing each
/// steep neighbour edge towards slope tan θ: the region that moves is exactly the set of cells on
/// edges steeper than θ (where it starts and how far it reaches), each transfer is an add on the
/// low cell and the same subtraction on the high cell (volume conserved per edge), and the result
/// is the θ-cone around every peak. `sweeps_per_step` and `relaxation` set over how many frames a
/// collapse completes; it ends when no slope exceeds tan θ + tolerance.

#include <algorithm>
#include <cmath>
#include <numbers>

#include "player/model/stages.hpp"

namespace np::food::detail {

namespace {

/// Allowed rise over one run for an edge, by axis (0: x, 1: y) and by which end is high
/// (0: the first cell, so material drops along +axis; 1: the second). In a tilted pan the angle
/// of repose holds in the world frame: a face dropping downhill may be θ - α steep in the pan
/// frame, one dropping uphill θ + α (α = the tilt's slope along the edge).
struct EdgeLimits {
  double rise[2][2];
  EdgeLimits(const Model& model, const Force& force, double extra) {
    const double theta = model.config.spill.angle_of_repose_deg * (std::numbers::pi / 180.0);
    const double lo = std::numbers::pi / 180.0, hi = 85.0 * std::numbers::pi / 180.0;
    for (int axis = 0; axis < 2; ++axis) {
      const double along = force.tilt_rad * (axis == 0 ? force.downhill.x() : force.downhill.y());
      rise[axis][0] = (std::tan(std::clamp(theta - along, lo, hi)) + extra) * model.cell_size_m;
      rise[axis][1] = (std::tan(std::clamp(theta + along, lo, hi)) + extra) * model.cell_size_m;
    }
  }
};

/// Edge ranges by axis: x-edges first, then y-edges (Model::edge_x_count).
struct AxisRange {
  std::size_t begin, end;
};
std::array<AxisRange, 2> axis_ranges(const Model& model) {
  const auto nx = static_cast<std::size_t>(model.edge_x_count);
  return {AxisRange{0, nx}, AxisRange{nx, model.edges.size()}};
}

/// Largest amount by which an edge's rise exceeds its limit (<= 0: nothing is steep).
double worst_excess(const Model& model, const EdgeLimits& lim, const std::vector<double>& f) {
  double worst = -1e300;
  const auto ranges = axis_ranges(model);
  for (int axis = 0; axis < 2; ++axis) {
    const double l0 = lim.rise[axis][0], l1 = lim.rise[axis][1];
    for (std::size_t k = ranges[axis].begin; k < ranges[axis].end; ++k) {
      const auto& e = model.edges[k];
      const double diff = f[e[0]] - f[e[1]];
      worst = std::max(worst, std::max(diff - l0, -diff - l1));
    }
  }
  return worst;
}

/// One Gauss-Seidel sweep over the edges in list order (deterministic).
void relax_sweep(const Model& model, const EdgeLimits& lim, double omega, std::vector<double>& f) {
  const auto ranges = axis_ranges(model);
  for (int axis = 0; axis < 2; ++axis) {
    const double l0 = lim.rise[axis][0], l1 = lim.rise[axis][1];
    for (std::size_t k = ranges[axis].begin; k < ranges[axis].end; ++k) {
      const auto& e = model.edges[k];
      const double diff = f[e[0]] - f[e[1]];
      // Equal areas: moving t of height moves S t of volume, so each transfer conserves it.
      if (diff > l0) {
        const double t = 0.5 * omega * (diff - l0);
        f[e[0]] -= t;
        f[e[1]] += t;
      } else if (-diff > l1) {
        const double t = 0.5 * omega * (-diff - l1);
        f[e[0]] += t;
        f[e[1]] -= t;
      }
    }
  }
}

}  // namespace

bool collapse_surface(const Model& model, State& state, const Force& force, std::vector<double>& out) {
  const CollapseConfig& cc = model.config.collapse;
  if (force.acts && !cc.while_worked) {  // the thesis's "when no force acts" (B7)
    state.collapse_active = false;
    state.collapse_steps = 0;
    return false;
  }
  const EdgeLimits target(model, force, 0.0), trigger(model, force, cc.tolerance);
  if (!state.collapse_active) {
    if (worst_excess(model, trigger, state.height_m) <= 0.0) return false;
    state.collapse_active = true;
    state.collapse_steps = 0;
  }
  std::copy(state.height_m.begin(), state.height_m.end(), out.begin());
  for (int s = 0; s < cc.sweeps_per_step; ++s) relax_sweep(model, target, cc.relaxation, out);
  ++state.collapse_steps;
  if (worst_excess(model, trigger, out) <= 0.0 || state.collapse_steps >= cc.max_steps) {
    state.collapse_active = false;
    state.collapse_steps = 0;
  }
  return true;
}

}  // namespace np::food::detail
