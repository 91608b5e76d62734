#pragma once
/// \file model_data.hpp
/// The compiled, immutable simulation model (the `Model` that model.hpp declares). Internal to
/// bake/sim and its tests: everything here is derived once from a ModelSpec by compile_model.
/// Flat arrays with offsets; every field names its shape and unit.

#include <Eigen/Core>

#include <cstdint>
#include <vector>

#include "bake/sim/model.hpp"
#include "bake/sim/spec.hpp"

namespace np::sim {

struct Model {
  ModelSpec spec;  ///< the validated input, kept for tool paths and pan constants

  // ---- topology (SPEC A1) ----
  int strands = 0;                           ///< S, number of noodles
  int masses = 0;                            ///< P
  int segments = 0;                          ///< G = P - S
  int tools = 0;                             ///< T
  std::vector<std::int32_t> strand_offsets;  ///< [S+1] noodle s owns masses [off[s], off[s+1])
  std::vector<std::int32_t> segment_offsets; ///< [S+1] noodle s owns segments [goff[s], goff[s+1])
  std::vector<std::int32_t> seg_mass;        ///< [G] first mass of segment g (the second is +1)
  std::vector<std::int32_t> seg_strand;      ///< [G] noodle of segment g
  std::vector<double> rest_length_m;         ///< [G] m, rest length of segment g
  std::vector<double> bend_rest_m;           ///< [G] m, rest length of the bend link across the
                                             ///< masses (g, g+2) of segments g, g+1 (unused for a
                                             ///< strand's last segment)

  // ---- masses ----
  double mass_kg = 0.0;       ///< mass of one point mass (all equal, SPEC A1)
  double inv_mass = 0.0;      ///< 1/kg
  Eigen::Vector3d gravity;    ///< m/s^2, (0, 0, -g)

  // ---- geometry ----
  double noodle_radius_m = 0.0;     ///< half the diameter: masses stay this far above the floor
  double contact_distance_m = 0.0;  ///< D of [3.5]: segment axes closer than this touch

  // ---- time ----
  double dt_s = 0.0;      ///< one step
  int substeps = 1;       ///< substeps per step
  double h_s = 0.0;       ///< one substep = dt / substeps
  int iterations = 1;     ///< XPBD constraint iterations per substep
  int steps_per_frame = 1;

  // ---- material (SPEC A2), per integrator family ----
  double k_stretch_n_m = 0.0;   ///< force integrators: stretch spring constant, N/m
  double k_bend_n_m = 0.0;      ///< force integrators: bend spring constant, N/m
  double c_stretch_ns_m = 0.0;  ///< force integrators: stretch dashpot, N s/m
  double c_bend_ns_m = 0.0;     ///< force integrators: bend dashpot, N s/m
  double alpha_stretch_m_n = 0.0; ///< XPBD: stretch compliance, m/N (0 = inextensible)
  double alpha_bend_m_n = 0.0;    ///< XPBD: bend compliance, m/N
  double xpbd_damping = 0.0;      ///< XPBD: fraction of the relative link velocity removed per substep

  // ---- broad phase ----
  double grid_cell_m = 0.0;  ///< uniform-grid cell edge
};

/// True when segments a and b are the same or neighbours on one noodle (share a mass): such
/// pairs are never candidates, contacts or interpenetrations.
inline bool segments_adjacent(const Model& m, std::int32_t a, std::int32_t b) {
  if (m.seg_strand[static_cast<std::size_t>(a)] != m.seg_strand[static_cast<std::size_t>(b)]) return false;
  const std::int32_t d = a > b ? a - b : b - a;
  return d <= 1;
}

/// Index helper: Eigen columns are Index (signed), vectors are size_t.
inline std::size_t uz(std::int64_t i) { return static_cast<std::size_t>(i); }

}  // namespace np::sim
