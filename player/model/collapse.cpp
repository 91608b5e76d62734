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

/// One Gauss-Seidel sweep over the edges in list order (deterministic).
void relax_sweep(const Model& model, double limit, double omega, std::vector<double>& f) {
  for (const auto& e : model.edges) {
    const double diff = f[e[0]] - f[e[1]];
    const double excess = std::abs(diff) - limit;
    if (excess <= 0.0) continue;
    const double t = 0.5 * omega * excess;  // equal areas: moving t of height moves S t of volume
    if (diff > 0.0) {
      f[e[0]] -= t;
      f[e[1]] += t;
    } else {
      f[e[0]] += t;
      f[e[1]] -= t;
    }
  }
}

}  // namespace

bool collapse_surface(const Model& model, State& state, const Force& force, std::vector<double>& out) {
  const CollapseConfig& cc = model.config.collapse;
  const double tan_theta = std::tan(model.config.spill.angle_of_repose_deg * (std::numbers::pi / 180.0));
  const double limit = tan_theta * model.cell_size_m;  // rise allowed over one run
  const double trigger = (tan_theta + cc.tolerance) * model.cell_size_m;
  if (force.acts) {  // "when no force acts" (B7): a worked pan keeps its pile
    state.collapse_active = false;
    state.collapse_steps = 0;
    return false;
  }
  if (!state.collapse_active) {
    double steepest = 0.0;
    for (const auto& e : model.edges) steepest = std::max(steepest, std::abs(state.height_m[e[0]] - state.height_m[e[1]]));
    if (steepest <= trigger) return false;
    state.collapse_active = true;
    state.collapse_steps = 0;
  }
  std::copy(state.height_m.begin(), state.height_m.end(), out.begin());
  for (int s = 0; s < cc.sweeps_per_step; ++s) relax_sweep(model, limit, cc.relaxation, out);
  ++state.collapse_steps;
  double steepest = 0.0;
  for (const auto& e : model.edges) steepest = std::max(steepest, std::abs(out[e[0]] - out[e[1]]));
  if (steepest <= trigger || state.collapse_steps >= cc.max_steps) {
    state.collapse_active = false;
    state.collapse_steps = 0;
  }
  return true;
}

}  // namespace np::food::detail
