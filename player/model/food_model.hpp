#pragma once
/// \file food_model.hpp
/// The player's solid-group manipulation model (SPEC part B) and the noodle mapping clock
/// (SPEC C2-C4), as one pure library: no I/O, no GL, no devices, no globals, deterministic,
/// allocation-free in `step`, never throws from `step`.
///
/// Shape (STYLE 2): `ModelConfig` (plain numbers, from YAML) -> `compile_model` -> const `Model`
/// (grid, active cells, neighbour / wall / quad index lists, the atlas loop) ; mutable `State`
/// (heights, texture coordinates, particles, clock, RNG) ; reused `Scratch` ; `Stats` (outputs,
/// per-stage seconds as the thesis's table 4.1 rows).
///
/// One frame:
///     F_b (B2) -> pan surface (B3 | B4) -> tool surface (B9) -> collapse surface (B7)
///     -> apply + volume conservation (B5) -> spills and particles (B6)
///     -> the visitor's motion (recognition) -> the clip it asks for (switching, issue 17)
///     -> texture sliding (B8) + noodle clock (C2-C4) on the playing clip
///
/// Frames: the heightfield lives in the *pan frame*: z along the pan's axis, the floor is z = 0,
/// the pan's axis is x = y = 0. World quantities (gravity, the pan's acceleration) are rotated into
/// the pan frame with `PanMotion::orientation`.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <vector>

#include "player/model/motion.hpp"

namespace np::food {

// ------------------------------------------------------------------------------------------------
// Configuration
// ------------------------------------------------------------------------------------------------

/// Which positive deformation surface the pan's motion adds each frame.
enum class SurfaceVariant {
  kHalfEllipticCylinder,  ///< SPEC B3, [2.3]-[2.14] (thesis §2.3.1); YAML `half_elliptic_cylinder`
  kHalfEllipsoid,         ///< SPEC B4, [2.15]-[2.18] (thesis §2.3.2); YAML `half_ellipsoid`
};

/// Initial shape of the food on the floor.
enum class InitialShape {
  kFlat,   ///< uniform layer over every cell; YAML `flat`
  kMound,  ///< paraboloid cap of radius `FoodConfig::mound_radius_m` at the centre; YAML `mound`
};

/// The pan and its heightfield grid (SPEC B1).
struct PanConfig {
  double radius_m = 0.1625;      ///< floor radius (thesis: 32.5 cm diameter), > 0
  double wall_height_m = 0.064;  ///< side wall height (thesis: 6.4 cm); the rim is spill boundary A's base, > 0
  /// Grid points across the pan's diameter (the bounding square is n x n points, spacing
  /// 2 r / (n - 1)); only points inside the circle are cells. 21 reproduces the thesis's 317 cells
  /// (the lattice points of a circle of radius 10 spacings). In [3, kMaxGridPointsAcross].
  int grid_points_across = 21;
  /// The finest grid a kiosk steps, maps and meshes within a few ms a frame (docs/player-model.md).
  static constexpr int kMaxGridPointsAcross = 256;
  /// Cells within this distance of the wall are the "side" cells N_side of [2.9]/[2.10]. A width
  /// in metres (not "the outer ring") keeps the wall load independent of the resolution. > 0.
  double wall_band_m = 0.017;
  /// Container-shape force F_c (SPEC B4 note): F_c = -k (G_c - axis), pulling the food to the
  /// centre of a curved, wok-like floor. 0 for the thesis's flat floor. N/m, >= 0.
  double container_stiffness_n_per_m = 0.0;
};

/// The food itself.
struct FoodConfig {
  double mass_kg = 0.4;             ///< m in |F_b| = m g sin(tilt) and -m a (SPEC B2), > 0
  double volume_m3 = 8.0e-4;        ///< initial V_c [2.2], > 0
  InitialShape shape = InitialShape::kMound;
  double mound_radius_m = 0.14;     ///< radius of the initial mound (0.14: slope 0.37 < tan θ), (0, pan radius]
  double gravity_m_s2 = 9.81;       ///< |g|, > 0
};

/// Half-elliptic cylinder surface (SPEC B3). The b-terms are per reference frame and scaled by
/// dt / reference_dt_s so the food's speed does not depend on the frame rate.
struct CylinderConfig {
  double t1_m = 0.06;               ///< T_1 [2.5]: semi-major axis a with no wall load, m, > 0
  double t2_per_m2 = 500.0;         ///< T_2 [2.8]: wall load F_N per m^3 of food at the wall, m/m^3, >= 0
  double t2p_m_per_n = 0.004;       ///< T'_2 [2.11]: height b per newton of |F_b|, m/N, >= 0
  double mu_n = 0.2;                ///< mu [2.11][2.16]: |F_b| below this moves nothing (B3, B4) and counts as "no force" (B7), N, >= 0
  double mu_kinetic = 0.02;         ///< mu' [2.11]: b reduction per sqrt(V_c), m / m^1.5, >= 0
  double nu_m = 0.05;               ///< nu [2.3]: distance of the axis ahead of G_c along F_b, m, >= 0
};

/// Half-ellipsoid surface (SPEC B4). The thesis reuses T'_1, T'_2, mu' with other units; these are
/// separate fields so each keeps one unit.
struct EllipsoidConfig {
  double t1p = 1.5;                 ///< T'_1 [2.15]: a' = T'_1 sqrt(V_c), 1/sqrt(m), > 0
  double t2p = 0.15;                ///< T'_2 [2.16]: b' = (|F_b| - mu'_e) T'_2 sqrt(V_c), 1/(N sqrt(m)), >= 0
  double mu_kinetic_n = 0.1;        ///< mu' [2.16]: kinetic friction force subtracted from |F_b|, N, >= 0
  double upsilon_m = 0.05;          ///< upsilon' [2.17]: centre ahead of G_c along F_b, m, >= 0
};

/// Spills (SPEC B6) and the two kinds of particles.
struct SpillConfig {
  double angle_of_repose_deg = 35.0;   ///< theta: steepest stable slope, also boundary A/B's cone, (0, 80)
  double particle_volume_m3 = 2.0e-6;  ///< spilled volume carried by one free-fall particle, > 0
  int max_free_particles = 1024;       ///< pool size of free-fall particles (more spill is still counted), >= 0
  double free_particle_lifetime_s = 2.0;  ///< a free-fall particle is dropped after this long, > 0
  double spill_speed_m_s = 0.3;        ///< outward speed a spilled particle starts with, >= 0
  int existence_particles = 600;       ///< existence-probability particles drawn over the cells, >= 0
  /// A cell with this height shows its particle with probability 1 (lower: proportionally less). > 0.
  double existence_reference_height_m = 0.03;
};

/// Collapse of steep piles (SPEC B7).
struct CollapseConfig {
  /// A collapse starts when some neighbour slope exceeds tan(theta) + tolerance and runs until
  /// none does. Slope = rise / run, dimensionless, > 0.
  double tolerance = 0.02;
  int sweeps_per_step = 2;          ///< relaxation sweeps over every edge per frame, in [1, 64]
  double relaxation = 0.5;          ///< fraction of an edge's excess height moved per sweep, (0, 1]
  int max_steps = 600;              ///< a collapse episode ends after this many frames at most, >= 1
  /// true: piles collapse while the pan is worked too (with θ taken in the world frame of the
  /// tilted pan), so the food piles against the wall at its angle of repose instead of as a ridge.
  /// false: the thesis's reading, collapse only when no force acts (|F_b| < μ).
  bool while_worked = true;
};

/// Texture sliding (SPEC B8).
struct TextureConfig {
  double lambda = 0.8;              ///< lambda [2.23]: velocity decay per frame, (0, 1)
  double gain_per_m = 20.0;         ///< gain on [2.24]'s sum (m^2 -> m of texture motion), 1/m, >= 0
  double max_offset_m = 0.08;       ///< |T_IJ| is clamped to this, m, > 0
};

/// The spatula (SPEC B9): one vertical rectangle, the blade.
struct SpatulaConfig {
  double width_m = 0.08;            ///< d: blade width (bottom edge length) = c of [2.29], > 0
  double height_m = 0.06;           ///< blade height above its bottom edge, > 0
  double t3_s = 0.15;               ///< T_3 [2.29]: a = T_3 |v . n|, s, >= 0
  double front_height_m = 0.015;    ///< b of [2.29]: height of the quarter-elliptic pile at the face, m, > 0
  double front_min_m = 0.02;        ///< a is at least this (so the pile always covers cells), m, > 0
  double min_speed_m_s = 0.01;      ///< below this face-normal speed the blade pushes nothing, m/s, >= 0
};

/// The noodle clock (SPEC C2-C4).
struct ClockConfig {
  double tau_m3_per_s = 2.0e-4;     ///< tau [3.10]: V_var above this speeds playback up, m^3/s, >= 0
  double span_m3_per_s = 1.0e-3;    ///< V_var - tau over which the rate goes from rest to worked, > 0
  double rest_rate = 0.3;           ///< playback rate (x atlas fps) at rest, >= 0
  double worked_rate = 1.5;         ///< playback rate (x atlas fps) when worked, >= rest_rate
  double smoothing_s = 0.25;        ///< time constant of the rate's approach to its target, >= 0
  double transition_probability = 0.3;  ///< chance a transition is taken when its frame is reached, [0, 1]
};

/// Every constant of the model. Defaults reproduce the thesis's pan and 317-cell grid;
/// docs/player-model.md lists each with unit, range and equation.
struct ModelConfig {
  SurfaceVariant surface = SurfaceVariant::kHalfEllipticCylinder;
  PanConfig pan;
  FoodConfig food;
  CylinderConfig cylinder;
  EllipsoidConfig ellipsoid;
  SpillConfig spill;
  CollapseConfig collapse;
  TextureConfig texture;
  SpatulaConfig spatula;
  ClockConfig clock;
  RecognitionConfig recognition;  ///< the visitor's motion from the input (issue 17)
  SwitchConfig switching;         ///< choosing and switching clips of a set (issue 17)
  double reference_dt_s = 1.0 / 60.0;  ///< frame length the per-frame constants were tuned at, s, > 0
  std::uint64_t seed = 1;              ///< seed of the particle / transition RNG
};

/// The baked animation's loop as the clock needs it (from atlas.json). Empty = no animation.
struct AtlasLoop {
  int frame_count = 0;                            ///< frames in the atlas, >= 0
  double fps = 28.0;                              ///< the atlas's playback rate at rate 1, > 0
  std::vector<std::array<int, 2>> transitions;    ///< (from, to) jumps between similar frames (C4)
  /// Optional: per-frame centroid of the noodles in metres relative to the frame centre
  /// (manifest centroid_uv converted with extent_m), [frame_count] or empty (= all at the centre).
  std::vector<Eigen::Vector2d> centroid_m;
};

/// One clip of a set: its loop and the motion it shows.
struct ClipSpec {
  AtlasLoop loop;
  Motion motion;
};

/// A set transition: frame `from_frame` of clip `from_clip` looks like frame `to_frame` of clip
/// `to_clip` (from_clip != to_clip), at `cost` noodle diameters (set.json `transitions`).
struct JumpSpec {
  int from_clip = 0;
  int from_frame = 0;
  int to_clip = 0;
  int to_frame = 0;
  double cost = 0.0;
};

/// The clips the player may play (a set; a plain atlas is a set of one with a rest clip).
struct ClipSetSpec {
  std::vector<ClipSpec> clips;
  std::vector<JumpSpec> transitions;
};

// ------------------------------------------------------------------------------------------------
// Model, State, Scratch, Stats
// ------------------------------------------------------------------------------------------------

/// Neighbour slots of a cell, in this order; -1 where the neighbour is outside the pan.
enum Neighbour { kPosX = 0, kNegX = 1, kPosY = 2, kNegY = 3 };

/// The compiled, constant model: the grid restricted to the pan's circle, with index lists.
struct Model {
  ModelConfig config;
  int grid_nx = 0;                               ///< grid points along x (bounding square)
  int grid_ny = 0;                               ///< grid points along y
  double cell_size_m = 0.0;                      ///< grid spacing h, m
  Eigen::Vector2d grid_origin_m{0.0, 0.0};       ///< position of grid point (0, 0), m (pan frame)
  std::vector<int> cell_i;                       ///< [N] grid column of each cell
  std::vector<int> cell_j;                       ///< [N] grid row of each cell
  std::vector<int> grid_to_cell;                 ///< [nx * ny] cell index of point (i, j) at i + nx j, -1 outside
  std::vector<Eigen::Vector2d> position_m;       ///< [N] m_ij, cell positions, m
  std::vector<double> area_m2;                   ///< [N] S, cell areas, m^2
  std::vector<std::array<int, 4>> neighbours;    ///< [N] +x, -x, +y, -y cell indices or -1
  std::vector<std::array<int, 2>> edges;         ///< [E] neighbouring cell pairs (each once), for slopes;
                                                 ///<     the second cell is the +x / +y neighbour of the first
  int edge_x_count = 0;                          ///< edges[0, edge_x_count) run along x, the rest along y
  std::vector<int> wall_cells;                   ///< [W] N_side: cells within wall_band_m of the wall
  std::vector<Eigen::Vector2d> wall_normal;      ///< [W] outward unit normal at each wall cell
  std::vector<double> rim_distance_m;            ///< [N] R - |m_ij|, distance to the wall, m
  std::vector<std::array<int, 4>> quads;         ///< [Q] corners (i,j), (i+1,j), (i+1,j+1), (i,j+1)
  std::vector<std::array<Eigen::Vector2d, 4>> quad_rel_m;  ///< [Q] m' [2.25]: corners relative to the quad centre, m
  AtlasLoop loop;                                ///< the noodle animation's loop
  std::vector<int> transition_offsets;           ///< [frame_count + 1] CSR into transition_targets
  std::vector<int> transition_targets;           ///< [T] target frame of each transition, by source frame
                                                 ///<     (loop and these two: clip 0's, the whole animation of a set of one)
  std::vector<ClipLoop> clips;                   ///< [C >= 1] every clip of the set, clip 0 = `loop`
  std::vector<CrossTransition> cross_transitions;///< set transitions, rows by (clip, frame) through ClipLoop::cross_offsets,
                                                 ///<     each row sorted by cost

  int cell_count() const { return static_cast<int>(position_m.size()); }
  int quad_count() const { return static_cast<int>(quads.size()); }
  /// Cell index of grid point (i, j), or -1 outside the grid or the pan.
  int cell_at(int i, int j) const;
};

/// A free-fall particle: spilled food leaving the pan (gravity only), pan frame.
struct FreeParticle {
  Eigen::Vector3f position_m;
  Eigen::Vector3f velocity_m_s;
  float age_s;
};

/// The noodle clock's state (C2-C4).
struct ClockState {
  double cursor = 0.0;        ///< frame position in [0, frame_count - 1]
  int direction = 1;          ///< +1 forward, -1 backward (ping-pong)
  double rate = 0.0;          ///< current playback rate (x atlas fps)
};

/// Everything that changes from frame to frame. Two States equal field by field step identically.
struct State {
  std::int64_t step = 0;
  double time_s = 0.0;
  std::vector<double> height_m;                 ///< [N] f, m
  std::vector<double> previous_height_m;        ///< [N] f at the previous frame (Δf of [2.24], [3.9])
  double initial_volume_m3 = 0.0;               ///< V_c at the start
  double spilled_volume_m3 = 0.0;               ///< total volume that left the pan
  double spill_carry_m3 = 0.0;                  ///< spilled volume not yet emitted as a particle
  Eigen::Vector2d gc_m{0.0, 0.0};               ///< G_c [2.4], m
  Eigen::Vector2d previous_gc_m{0.0, 0.0};      ///< G_c at the previous frame ([2.22])
  std::vector<Eigen::Vector2d> tex_offset_m;    ///< [Q] T_IJ [2.21], m in the pan plane
  std::vector<Eigen::Vector2d> tex_velocity_m;  ///< [Q] v_IJ [2.23], m per frame
  std::vector<Eigen::Vector3f> existence_m;     ///< [P] existence-probability particles; the first
                                                ///<     `existence_visible` are shown
  int existence_visible = 0;
  std::vector<FreeParticle> free_particles;     ///< [<= max_free_particles] live free-fall particles
  bool collapse_active = false;                 ///< a collapse episode is running (B7)
  int collapse_steps = 0;                       ///< frames the current episode has run
  ClockState clock;
  RecognizerState recognizer;                   ///< the visitor's motion over the sliding window
  ClipState clips;                              ///< which clip plays, and the switch under way
  bool spatula_had_pose = false;                ///< the spatula was active last frame
  Eigen::Vector3d spatula_prev_position_m{0.0, 0.0, 0.0};
  double spatula_prev_yaw_rad = 0.0;
  std::uint64_t rng = 0;                        ///< RNG state (SplitMix64)
};

/// Reused buffers; sized once by `make_scratch`, never grown inside `step`.
struct Scratch {
  std::vector<double> pan_add_m;        ///< [N] the pan surface added this frame
  std::vector<double> tool_delta_m;     ///< [N] tool removal + re-addition this frame
  std::vector<double> collapse_m;       ///< [N] heights after the collapse sweeps
  std::vector<double> boundary_m;       ///< [N] spill boundary per cell (exact near it, a lower bound elsewhere)
};

/// Table 4.1's model rows, in step order.
/// kRecognition (the visitor's motion) and kSwitching (choosing the clip) run before the clock.
enum class Stage {
  kPanSurface = 0, kToolSurface, kCollapseSurface, kApply, kParticles, kRecognition, kSwitching, kMapping, kCount
};
/// Stage names as printed by benchmarks and `--stats` ("pan_surface", ...).
const char* stage_name(Stage s);

/// What one frame did. Overwritten by every `step`.
struct Stats {
  double volume_m3 = 0.0;               ///< heightfield volume after the step
  double spilled_m3 = 0.0;              ///< total spilled so far (== State::spilled_volume_m3)
  double spilled_step_m3 = 0.0;         ///< spilled this frame
  Eigen::Vector2d gc_m{0.0, 0.0};       ///< G_c after the step
  Eigen::Vector2d fb_n{0.0, 0.0};       ///< F_b (B2), N, pan plane (includes F_c)
  double tilt_rad = 0.0;                ///< angle between the pan axis and world up
  double surface_a_m = 0.0;             ///< a [2.5] (or a' [2.15]) used this frame
  double surface_b_m = 0.0;             ///< b [2.11] (or b' [2.16]) used this frame, >= 0
  double tool_removed_m3 = 0.0;         ///< V_sub [2.28] as a volume (sum of S v_sub)
  double tool_added_m3 = 0.0;           ///< volume re-added in front of the tool ([2.31]); == removed unless spilled
  double tool_spilled_m3 = 0.0;         ///< removed volume with no cell in front of the blade: over the rim
  int tool_cells = 0;                   ///< cells the blade interfered with
  double max_slope = 0.0;               ///< steepest neighbour slope after the step (rise / run)
  bool collapse_active = false;
  double v_var_m3_per_s = 0.0;          ///< V_var [3.9] (with S, per second)
  double clock_rate = 0.0;              ///< playback rate (x atlas fps)
  double clock_frame = 0.0;             ///< frame cursor after the step
  Eigen::Vector2d animation_offset_m{0.0, 0.0};  ///< C3: where to place the animation's frame centre
  Motion motion;                        ///< what the recogniser saw this frame
  int clip = 0;                         ///< the clip playing after the step
  bool switched = false;                ///< a switch happened this frame: `switch_event` says which
  SwitchEvent switch_event;
  int fade_clip = -1;                   ///< the clip fading out, -1 = none
  double fade_frame = 0.0;              ///< its frame position
  double fade_weight = 0.0;             ///< its share of the picture, (0, 1] while fading
  int free_particles = 0;
  int existence_visible = 0;
  std::array<double, static_cast<int>(Stage::kCount)> stage_s{};  ///< seconds per stage this frame
  double total_s = 0.0;                 ///< seconds for the whole step
};

// ------------------------------------------------------------------------------------------------
// Inputs
// ------------------------------------------------------------------------------------------------

/// The pan's pose and motion this frame (from the input layer).
struct PanMotion {
  double dt_s = 1.0 / 60.0;                                        ///< frame length, s, > 0
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< pan -> world attitude, identity = level
  Eigen::Vector3d accel_m_s2 = Eigen::Vector3d::Zero();            ///< pan's linear acceleration, world frame, gravity excluded
  Eigen::Vector3d angular_velocity_rad_s = Eigen::Vector3d::Zero();  ///< world frame (reported, not yet used by B2)
};

/// The spatula this frame. yaw 0: the blade's bottom edge runs along +x and its face normal is +y.
struct SpatulaInput {
  bool active = false;                                   ///< false: no tool in the pan
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  ///< pan frame, centre of the blade's bottom edge
  double yaw_rad = 0.0;                                  ///< rotation about z
};

// ------------------------------------------------------------------------------------------------
// Entry points
// ------------------------------------------------------------------------------------------------

/// Builds the grid and index lists. `config` must have passed validation (player/config does it);
/// `loop` may be empty (frame_count 0): the clock then stays at 0.
Model compile_model(const ModelConfig& config, const AtlasLoop& loop = {});
/// The same for a set of clips (at least one; clip 0 is what plays first). Transitions naming
/// clips or frames outside the set, or costing more than `config.switching.max_cost`, are dropped.
Model compile_model(const ModelConfig& config, const ClipSetSpec& set);
/// The food at rest in its initial shape, G_c computed, particles drawn, clock at frame 0.
State initial_state(const Model& model);
/// Buffers sized for `model`.
Scratch make_scratch(const Model& model);
/// One frame: pure, deterministic, allocation-free, never throws. dt_s <= 0 or non-finite input
/// leaves the state unchanged except for Stats.
void step(const Model& model, State& state, Scratch& scratch, Stats& stats, const PanMotion& motion,
          const SpatulaInput& spatula);

// ------------------------------------------------------------------------------------------------
// Read accessors for the renderer
// ------------------------------------------------------------------------------------------------

/// Heightfield volume V_c [2.1][2.2] = sum S f, m^3.
double volume(const Model& model, const State& state);
/// G_c [2.4] of heights `f` (pan-frame xy, m); the pan centre when the volume is zero.
Eigen::Vector2d centre_of_gravity(const Model& model, const std::vector<double>& f);
/// Steepest 4-neighbour slope |f_i - f_j| / |m_i - m_j| of heights `f` (rise / run).
double max_slope(const Model& model, const std::vector<double>& f);
/// Position (pan frame, m) of grid point (i, j), whether or not it is a cell.
Eigen::Vector2d grid_point_m(const Model& model, int i, int j);
/// Texture coordinate of corner k (0..3, in `Model::quads` order) of quad q: the corner's
/// position minus the quad's sliding offset T_IJ minus the animation offset (C3), mapped from a
/// square of side `extent_m` centred on the pan axis to [0, 1]^2 (u along +x, v along +y).
Eigen::Vector2f quad_uv(const Model& model, const State& state, int q, int k, double extent_m);
/// The noodle clock's frame position, in [0, frame_count - 1] of the playing clip (0 without an atlas).
double clock_frame(const State& state);
/// The clip playing (an index into Model::clips).
inline int clock_clip(const State& state) { return state.clips.clip; }
/// C3: offset (m, pan frame) at which to draw the animation's frame centre so that its
/// centroid lands on G_c.
Eigen::Vector2d animation_offset_m(const Model& model, const State& state);
/// C3 for frame position `cursor` of clip `clip` (the clip fading out uses its own centroids).
Eigen::Vector2d animation_offset_m(const Model& model, const State& state, int clip, double cursor);

// ------------------------------------------------------------------------------------------------
// The visitor's motion and the clip it asks for (issue 17; also run inside `step`)
// ------------------------------------------------------------------------------------------------

/// The sample the recogniser keeps of one frame's input.
MotionSample motion_sample(const PanMotion& motion, const SpatulaInput& spatula);
/// Adds `sample` to the ring and recognises the motion over the window; stores it in
/// `rs.motion` and returns it. Pure, allocation-free, O(window).
Motion recognize_motion(const RecognitionConfig& config, RecognizerState& rs, const MotionSample& sample);
/// The clip of `model` that best shows `motion`: same kind, then axis or sense, then the nearest
/// frequency and amplitude (log ratios); else the first rest clip; else clip 0.
int best_clip(const Model& model, const Motion& motion);
/// The blade's four corners (pan frame, m): bottom-left, bottom-right, top-right, top-left.
std::array<Eigen::Vector3d, 4> spatula_corners(const Model& model, const SpatulaInput& spatula);
/// 64-bit hash of every State field (determinism tests, benchmarks).
std::uint64_t state_hash(const State& state);

}  // namespace np::food
