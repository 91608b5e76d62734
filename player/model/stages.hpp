#pragma once
/// \file stages.hpp
/// Internal: the stages `step` runs, one file each (force.cpp, surface_cylinder.cpp, ...), and the
/// model's own RNG. Not part of the public API; include food_model.hpp instead.

#include <cmath>
#include <cstdint>

#include "player/model/food_model.hpp"

namespace np::food::detail {

/// SplitMix64 (Steele, Lea, Flood 2014): tiny, fast, and ours, so results do not depend on the
/// standard library's distributions.
inline constexpr std::uint64_t kRngGamma = 0x9E3779B97F4A7C15ull;
/// SplitMix64's output function: the k-th draw after state s is rng_mix(s + k * kRngGamma), so
/// many draws can be computed independently (no loop-carried dependency).
inline std::uint64_t rng_mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}
inline std::uint64_t rng_next(std::uint64_t& s) {
  std::uint64_t z = (s += kRngGamma);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}
/// Uniform in [0, 1) with 53 random bits.
inline double rng_uniform(std::uint64_t& s) { return static_cast<double>(rng_next(s) >> 11) * 0x1.0p-53; }

/// The force on the food this frame (B2), in the pan frame.
struct Force {
  Eigen::Vector2d fb_n{0.0, 0.0};        ///< F_b = tilt + shake + F_c, N
  double tilt_rad = 0.0;                 ///< angle between the pan axis and world up
  Eigen::Vector2d downhill{0.0, 0.0};    ///< unit in-plane downhill direction (zero when level)
  Eigen::Vector3d gravity_pan{0.0, 0.0, -9.81};  ///< gravity in the pan frame, m/s^2
  bool acts = false;                     ///< |F_b| >= mu: the food moves (B3 [2.11], B4 [2.16], B7)
};

/// What the tool stage did (B9).
struct ToolResult {
  bool pushing = false;                  ///< the blade moved through the food this frame
  Eigen::Vector2d push_dir{0.0, 0.0};    ///< unit face normal in the direction of motion
  double removed_m3 = 0.0;               ///< V_sub as a volume
  double added_m3 = 0.0;                 ///< re-added in front of the blade
  double spilled_m3 = 0.0;               ///< removed with no cell in front: pushed over the rim
  int cells = 0;                         ///< interfering cells
};

/// What the pan surface stage added (B3/B4), for Stats.
struct SurfaceResult {
  double a_m = 0.0;
  double b_m = 0.0;
};

/// B2: tilt (m g sin θ downhill) + shake (-m a in-plane) + container shape F_c.
Force compute_force(const Model& model, const State& state, const PanMotion& motion);

/// B3 [2.3]-[2.14]: writes the half-elliptic cylinder's heights into `add` ([N], zero elsewhere).
SurfaceResult surface_cylinder(const Model& model, const State& state, const Force& force, double dt_scale,
                               std::vector<double>& add);
/// B4 [2.15]-[2.18]: writes the half-ellipsoid's heights into `add`.
SurfaceResult surface_ellipsoid(const Model& model, const State& state, const Force& force, double dt_scale,
                                std::vector<double>& add);

/// [2.27] v_sub of one cell with surface f and swept band [h_low, h_high] (SPEC's reading).
double swept_removal(double f, double h_low, double h_high);

/// B9 [2.26]-[2.31]: the blade's removal and re-addition as a signed height change in `delta`.
/// Updates the State's previous-pose fields.
ToolResult tool_surface(const Model& model, State& state, const SpatulaInput& spatula, double dt_s,
                        std::vector<double>& delta);

/// B7: relaxes steep edges of `state.height_m` into `out` (heights after collapse, [N]).
/// Returns false (and leaves `out` untouched) when no collapse runs this frame.
bool collapse_surface(const Model& model, State& state, const Force& force, std::vector<double>& out);

/// B6: spill boundaries A (tilt) and B (tool push); removes the volume above them, emits
/// free-fall particles, advances the live ones. Returns the volume spilled this frame.
double spill(const Model& model, State& state, Scratch& scratch, const Force& force, const ToolResult& tool,
             double dt_s);
/// B6: draws the existence-probability particles from the cell heights.
void draw_existence_particles(const Model& model, State& state);

/// B8 [2.21]-[2.25]: per-quad texture velocity and offset. Needs G_c and the previous heights.
void slide_textures(const Model& model, State& state);

/// C2-C4: V_var [3.9] -> rate [3.10] -> ping-pong cursor with transition jumps; a planned set
/// transition is taken when the cursor crosses its frame, and a fading clip plays on. Returns V_var.
double advance_clock(const Model& model, State& state, double dt_s);

/// Compiles `set` into `model.clips` and `model.cross_transitions` (always at least one clip).
void build_clip_set(Model& model, const ClipSetSpec& set);
/// Choosing and switching (issue 17): hysteresis on the best clip for the recognised motion, then
/// a plan to take the cheapest set transition on the cursor's path within reach, else a fade.
void choose_clip(const Model& model, State& state, double dt_s);
/// Makes clip `to` the playing one and logs the switch (`cost` < 0: a cross-fade).
void take_switch(State& state, int to, int from_frame, int to_frame, double cost, double dt_s);

}  // namespace np::food::detail
