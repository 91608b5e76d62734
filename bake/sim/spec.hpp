#pragma once
/// \file spec.hpp
/// The simulation's input, in plain numbers: what the scene loader (bake/scene) fills from YAML
/// and `compile_model` turns into a `Model`. No YAML, no I/O here. SI units throughout; z is up
/// and the pan floor is z = 0, the pan's axis is x = y = 0.

#include <cstdint>
#include <string>
#include <vector>

namespace np::sim {

/// Time integrator (SPEC A3). kExplicitEuler is the thesis's [3.1]-[3.3], kept to reproduce it
/// (unstable for stiff springs unless dt is tiny); kSymplecticEuler updates the velocity first
/// (stable for dt below stable_dt_estimate_s); kXpbd (the default) is XPBD in the "Small Steps"
/// form: many substeps, one constraint iteration each, unconditionally stable.
enum class Integrator { kExplicitEuler, kSymplecticEuler, kXpbd };
/// Noodle-noodle contact response (SPEC A4): the thesis's whole-velocity exchange [3.7]/[3.8],
/// or an impulse along the closest-point normal with barycentric weights and friction.
enum class ContactModel { kThesis, kImpulse };
/// How candidate segment pairs are found. Both must find exactly the same pairs.
enum class Broadphase { kGrid, kBrute };
/// How a tool moves in the xy plane (SPEC A5).
enum class PathKind { kRandomWalk, kCircle, kFigure8, kKeyframes };

/// What a pan motion component drives: translation along world x or y (m), or a tilt about the
/// pan's x or y axis (rad). The pose is the sum of all components (see PanSpec::motion).
enum class PanChannel { kX, kY, kTiltX, kTiltY };
enum class PanMotionKind { kSine, kCircle, kKeyframes };

/// A keyframe of the pan's pose: at t_s the pan is displaced by (x_m, y_m) and tilted.
struct PanKeyframe {
  double t_s = 0.0;
  double x_m = 0.0;
  double y_m = 0.0;
  double tilt_x_rad = 0.0;
  double tilt_y_rad = 0.0;
};

/// One scripted component of the pan's rigid motion (docs/scene.md, pan.motion).
struct PanMotion {
  PanMotionKind kind = PanMotionKind::kSine;
  PanChannel channel = PanChannel::kX;  ///< sine: what it drives
  double amplitude = 0.0;     ///< sine: peak value, m or rad; circle: radius, m
  double frequency_hz = 1.0;  ///< sine, circle: cycles per second
  double phase_rad = 0.0;     ///< sine, circle: phase at start_s
  bool clockwise = false;     ///< circle: seen from above
  double start_s = 0.0;       ///< sine, circle: the motion begins (before: no displacement)
  double ramp_s = 0.0;        ///< sine, circle: the amplitude rises from 0 over this long (smoothstep)
  double stop_s = 1e300;      ///< sine, circle: the amplitude has fallen back to 0 here (over ramp_s)
  bool smooth = false;        ///< keyframes: Catmull-Rom cubic (true) or linear (false) in between
  std::vector<PanKeyframe> keyframes;  ///< keyframes: sorted by t_s
};

/// The pan: a flat floor at z = 0 bounded by a vertical cylindrical wall (SPEC A5), in the pan's
/// own frame; `motion` moves that frame rigidly in the world (no motion: the frames coincide).
struct PanSpec {
  double radius_m = 0.1625;        ///< floor radius (thesis: 32.5 cm diameter)
  double wall_height_m = 0.064;    ///< side wall height (thesis: 6.4 cm)
  double floor_restitution = 0.1;  ///< normal restitution against the floor, [0, 1]
  double floor_friction = 0.4;     ///< Coulomb friction coefficient against the floor, >= 0
  double wall_restitution = 0.1;   ///< normal restitution against the wall, [0, 1]
  double wall_friction = 0.2;      ///< Coulomb friction coefficient against the wall, >= 0
  /// The pan's rigid motion, summed over components: translation (x, y) in the world and the
  /// rotation R = R_y(tilt_y) R_x(tilt_x) about the floor's centre. Tools follow the pan.
  std::vector<PanMotion> motion;
};

/// Noodles: all equal (SPEC A1), `count` chains of `masses_per_noodle` point masses.
struct NoodleSpec {
  int count = 50;                  ///< number of noodles
  int masses_per_noodle = 6;       ///< point masses per noodle (segments = masses - 1), >= 2
  double length_m = 0.10;          ///< rest length of a whole noodle
  double diameter_m = 0.002;       ///< noodle thickness, < segment length
  double mass_kg = 0.003;          ///< mass of a whole noodle (spread evenly over its masses)
  /// F_S, the stretch spring between consecutive masses (rest length = segment length).
  /// * kXpbd: a fraction s in (0, 1]; the distance constraint gets compliance
  ///   alpha = (1/s - 1) * tau^2 / m with tau = 1 ms and m one point mass, i.e. s = 1 is
  ///   inextensible and s < 1 behaves like a spring of k = m / ((1/s - 1) tau^2) N/m,
  ///   independent of dt and substeps (s = 0.5: k = m / tau^2).
  /// * kExplicitEuler, kSymplecticEuler: the spring constant k in N/m (e.g. 50..2000); large k
  ///   needs a small dt (stable_dt_estimate_s).
  double stretch_stiffness = 1.0;
  /// F_R, the bending spring across two adjacent segments (masses i and i+2, rest length = two
  /// segment lengths, i.e. straight). Same convention as stretch_stiffness per integrator.
  /// It acts equally and oppositely on its two ends, so it conserves linear momentum.
  double bend_stiffness = 0.05;
  /// F_D, damping, >= 0.
  /// * kExplicitEuler, kSymplecticEuler: each spring's dashpot as a ratio of critical damping,
  ///   c = damping * 2 sqrt(k m / 2).
  /// * kXpbd: each substep removes 1 - exp(-damping * h / tau) (tau = 1 ms) of the relative
  ///   velocity along every stretch and bend link (about `damping` of it per millisecond).
  double damping = 0.02;
};

/// Where noodles start (thesis: dropped into the pan).
struct PlacementSpec {
  double drop_height_m = 0.03;     ///< lowest starting height of a noodle above the floor
  double layer_spacing_m = 0.004;  ///< vertical gap between successive noodles as they are stacked
  double radius_fraction = 0.7;    ///< noodles start inside this fraction of the pan radius, (0, 1]
  double curl = 0.3;               ///< random bend of the initial shape, 0 = straight, 1 = strongly wavy
};

/// Noodle-noodle (and tool-noodle) contact (SPEC A4).
struct ContactSpec {
  ContactModel model = ContactModel::kImpulse;
  Broadphase broadphase = Broadphase::kGrid;
  double restitution = 0.2;  ///< e in [3.7]/[3.8], [0, 1]
  double friction = 0.3;     ///< Coulomb friction between noodles (impulse model), >= 0
  double distance_m = 0.0;   ///< D in [3.5]; 0 means "the noodle diameter"
};

/// A point of a keyframed tool path: at time t_s the tool axis is at (x_m, y_m).
struct Keyframe {
  double t_s = 0.0;
  double x_m = 0.0;
  double y_m = 0.0;
};

/// A vertical chopstick moving in the xy plane along a scripted path (SPEC A5).
struct ToolSpec {
  double radius_m = 0.004;    ///< chopstick radius
  double height_m = 0.08;     ///< length of the vertical segment, from the floor up
  PathKind path = PathKind::kRandomWalk;
  double center_x_m = 0.0;    ///< circle/figure-8 centre, random-walk start
  double center_y_m = 0.0;
  double radius_path_m = 0.06;///< circle radius / figure-8 half-width / random-walk bound (from centre)
  double period_s = 2.0;      ///< one circle or figure-8 loop
  double speed_m_s = 0.15;    ///< random walk: mean speed
  double turn_rate = 4.0;     ///< random walk: how quickly the heading wanders, rad/sqrt(s)
  std::vector<Keyframe> keyframes;  ///< keyframes path: sorted by t_s, linear in between
};

/// Solver settings (SPEC A3).
struct SolverSpec {
  Integrator integrator = Integrator::kXpbd;
  double dt_s = 1.0 / 28.0 / 8.0;  ///< step size
  int substeps = 4;                ///< substeps per step
  int iterations = 1;              ///< constraint iterations per substep (XPBD)
  double gravity_m_s2 = 9.81;      ///< |g|, along -z
  /// Impulse contact model, opt-in: a noodle whose masses all stay slower than `rest_speed_m_s`
  /// for `rest_after_s` rests (held still, its contacts with other resting noodles not solved)
  /// until a tool comes near, a faster noodle touches it, or the pan moves. false (the default):
  /// every noodle is simulated every step.
  bool rest = false;
  double rest_speed_m_s = 0.01;
  double rest_after_s = 0.25;
};

/// Everything the simulation needs, as the scene file states it.
struct ModelSpec {
  std::string name = "scene";
  std::uint64_t seed = 1;
  double duration_s = 10.0;
  double fps = 28.0;
  PanSpec pan;
  NoodleSpec noodles;
  PlacementSpec placement;
  ContactSpec contact;
  std::vector<ToolSpec> tools;
  SolverSpec solver;
};

}  // namespace np::sim
