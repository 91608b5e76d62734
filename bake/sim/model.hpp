#pragma once
/// \file model.hpp
/// The spring-mass noodle simulation's public surface (SPEC part A): a const `Model` compiled
/// once from a `ModelSpec`, a mutable `State` (exactly what a checkpoint stores), reusable
/// `Scratch` buffers and per-step `Stats`. One entry point: `step`.
///
/// CONTRACT pinned by the lead for the parallel build-out: sim-core implements it (and may add
/// members and functions); bake-io calls it. Do not rename or remove what is declared here.

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <vector>

#include "bake/sim/spec.hpp"

namespace np::sim {

/// Configuration compiled from a ModelSpec: topology, rest lengths, inverse masses, stiffness,
/// pan, tool paths, step size. Never changes during a run. Members are sim-core's to define.
struct Model;

/// Builds the model. `spec` must already be validated (bake/scene does that with diagnostics).
std::shared_ptr<const Model> compile_model(const ModelSpec& spec);

/// Topology of a compiled model, as clip.h5 stores it.
const std::vector<std::int32_t>& strand_offsets(const Model& model);  ///< [S+1]
int mass_count(const Model& model);   ///< P
int tool_count(const Model& model);   ///< T
double step_dt_s(const Model& model); ///< seconds one `step` advances
/// The contact distance D, m: `contact.distance_m`, or the noodle diameter when that is 0.
double contact_distance_m(const Model& model);
/// Steps per recorded frame: round(1 / (fps * dt)), at least 1.
int steps_per_frame(const Model& model);
/// A step size estimated to be stable for the model's integrator (for blow-up hints), s.
double stable_dt_estimate_s(const Model& model);

/// Everything that evolves. A checkpoint stores exactly these fields; resuming from them
/// continues bit-identically.
struct State {
  Eigen::Matrix3Xd x;                 ///< [3 x P] m, positions
  Eigen::Matrix3Xd v;                 ///< [3 x P] m/s, velocities
  Eigen::Matrix3Xd tool;              ///< [3 x T] m, tool axis foot points (z = 0)
  Eigen::Matrix3Xd tool_aux;          ///< [3 x T] tool path state (random walk heading, ...)
  std::array<std::uint64_t, 4> rng{}; ///< the simulation's own RNG state
  std::int64_t step = 0;              ///< steps taken since t = 0
  /// [S] steps each noodle has stayed slow (capped once it rests; rest.cpp); all 0 without rest.
  std::vector<std::uint64_t> calm;
};

/// Calls `f(name, std::span<double>)` for every float64 field of `state` and
/// `f(name, std::span<std::uint64_t>)` for every integer field (step is visited as a
/// one-element uint64 span via a bit cast), in a fixed order. Checkpoints, hashes and equality
/// tests iterate State only through this, so a forgotten field breaks them all.
template <class F>
void for_each_field(State& state, F&& f);
template <class F>
void for_each_field(const State& state, F&& f);

/// The initial state: noodles placed above the pan from `spec.placement` and the seed, at rest;
/// tools at their path's t = 0. Deterministic.
State initial_state(const Model& model);

/// Per-step outputs (the clip's /frames/stats are those of a frame's last step).
struct Stats {
  std::int32_t contacts = 0;           ///< segment-segment + segment-tool contacts resolved
  double kinetic_energy_j = 0.0;       ///< sum 1/2 m |v|^2
  float max_strain = 0.0f;             ///< max |l - l0| / l0 over segments
  std::int32_t interpenetrations = 0;  ///< non-neighbour segment pairs closer than D/2
  bool finite = true;                  ///< false if any position or velocity is NaN/Inf
  std::int32_t resting_masses = 0;     ///< masses of the noodles at rest this step (solver.rest)
};

/// Reused buffers (broad-phase grid, contact lists, per-worker buffers) and the worker threads.
/// `threads` = 1 is the reference; any thread count gives bit-identical results.
class Scratch {
 public:
  Scratch(const Model& model, int threads);
  ~Scratch();
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;
  struct Impl;
  Impl& impl() { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

/// What `step` measures into Stats. kAll: everything. kCheap: all but the interpenetration
/// count, which needs a pair query of its own (Stats::interpenetrations is then -1). A bake
/// counts on the last step of each frame, the step whose stats the clip records.
enum class StatsDetail { kAll, kCheap };

/// Advances `state` by one step of `step_dt_s(model)` (with the model's substeps). Pure,
/// deterministic, never throws. Allocation-free: Scratch reserves its buffers for piles as dense
/// as the 1000 x 40 benchmark's; only a denser pile grows one (geometrically, a few times).
void step(const Model& model, State& state, Scratch& scratch, Stats& stats,
          StatsDetail detail = StatsDetail::kAll);

/// Where a step's time goes, summed over the steps taken while profiling was on (bench_sim
/// --phases). Profiling reads the clock around each phase; it never changes the results.
struct PhaseTimes {
  static constexpr int kCount = 7;
  static constexpr std::array<const char*, kCount> kNames = {"broad", "integrate", "tools", "narrow",
                                                              "solve", "pan", "stats"};
  std::array<double, kCount> seconds{};  ///< s per phase, in kNames order
  std::int64_t broad_queries = 0;        ///< broad-phase queries run (at most one per substep)
  std::int64_t refreshed = 0;            ///< segments those queries refreshed (impulse model: the
                                         ///< rest kept their listed pairs)
  std::int64_t substeps = 0;             ///< substeps timed
  std::int64_t steps = 0;                ///< steps timed
  std::int64_t pairs = 0;                ///< candidate pairs, summed over the steps
  std::int64_t contacts = 0;             ///< contact candidates (impulse model), summed over the steps
  std::int64_t active = 0;               ///< contacts the response acted on, summed over the substeps
  std::int64_t extra_passes = 0;         ///< position passes added for contacts still deep (impulse model)
};
void set_profiling(Scratch& scratch, bool on);
PhaseTimes phase_times(Scratch& scratch);

/// Where two tools come closest over a bake of `frames` frames (every substep of its frames - 1
/// intervals; the caller knows the bake's frame count, bake::Scene::frame_count).
struct ToolApproach {
  double gap_m = std::numeric_limits<double>::infinity();  ///< m, between the two surfaces (< 0: overlap)
  double at_s = 0.0;  ///< s, when
  int a = -1, b = -1; ///< the two tools (a < b); -1 with fewer than two tools
};
/// The paths do not depend on the noodles, so this is exactly what `step` will make of them:
/// noodles caught between two tools closing to a narrow gap can only be crushed.
ToolApproach closest_tool_approach(const Model& model, std::int64_t frames);

/// The pan's rigid pose at a time: a point p of the pan's frame is at R p + d in the world.
struct PanPose {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  Eigen::Vector3d d = Eigen::Vector3d::Zero();
  Eigen::Vector3d to_world(const Eigen::Vector3d& p) const { return R * p + d; }
  Eigen::Vector3d to_pan(const Eigen::Vector3d& x) const { return R.transpose() * (x - d); }
};
/// The pose of `spec.motion` at `t_s` (identity without motion). Pure.
PanPose pan_pose(const PanSpec& spec, double t_s);
/// The pan's pose in `model` at `t_s`.
PanPose pan_pose(const Model& model, double t_s);
/// True when the model's pan has a motion.
bool pan_moves(const Model& model);

/// Centre of gravity of all masses, m.
Eigen::Vector3d centroid(const State& state);

/// FNV-1a 64-bit hash over every State field (for benchmarks and determinism tests).
std::uint64_t state_hash(const State& state);

}  // namespace np::sim

#include "bake/sim/state_fields.inl"
