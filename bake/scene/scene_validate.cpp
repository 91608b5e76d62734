// Step 3 of scene loading: checks that involve more than one key. Each problem is reported at
// the place of the key the user should change.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "bake/scene/scene.hpp"
#include "bake/sim/model.hpp"

namespace np::bake {
namespace {

// Validation compiles the model to check the tools apart (about 70 bytes a mass), so the count
// is kept where that stays well under 1 GiB; the largest shipped scene has 11,250 masses.
constexpr double kMaxMasses = 5'000'000.0;
// Validation follows the tools through every substep of the bake; the longest shipped scene
// (paper-thesis.yaml) takes 10^6.
constexpr double kMaxBakeSubsteps = 1e7;
// The pan's motion bounds (docs/scene.md): a hand swings a 30 cm pan at a few tenths of a metre
// per second and tilts it by tens of degrees; well past these the solver's contacts (found once
// per step) could no longer hold the pile in the pan.
constexpr double kMaxPanSpeed_m_s = 2.0;
constexpr double kMaxPanTilt_rad = 45.0 * std::numbers::pi / 180.0;
constexpr double kMaxPanTurn_rad_s = 10.0;
constexpr double kDeg = std::numbers::pi / 180.0;

std::string num(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

class Checker {
 public:
  Checker(const Scene& s, Diagnostics& d) : s_(s), d_(d) {}

  void report(const std::string& key, const std::string& message, const std::string& fix) {
    const SourcePos p = s_.where.at(key);
    d_.add({s_.file, p.line, p.column, key, message, fix});
  }

  void noodles() {
    const sim::NoodleSpec& n = s_.model.noodles;
    const int segments = n.masses_per_noodle - 1;
    const double segment_m = n.length_m / segments;
    if (!(n.diameter_m < segment_m)) {
      const int max_segments = static_cast<int>(std::floor(n.length_m / n.diameter_m - 1e-9));
      report("noodles.diameter_m",
             "diameter " + num(n.diameter_m) + " m is not smaller than the segment length " + num(segment_m) +
                 " m (length_m " + num(n.length_m) + " / " + std::to_string(segments) + " segments)",
             max_segments >= 1 ? "use a diameter below " + num(segment_m) + " m or at most " +
                                     std::to_string(max_segments + 1) + " masses_per_noodle"
                               : "use a diameter below " + num(segment_m) + " m");
    }
    const double D = s_.model.contact.distance_m;
    if (D > 0.0 && !(D < segment_m)) {
      report("contact.distance_m",
             "contact distance " + num(D) + " m is not smaller than the segment length " + num(segment_m) + " m",
             "use a distance below " + num(segment_m) + " m, or 0 for the noodle diameter");
    }
    if (static_cast<double>(n.count) * n.masses_per_noodle > kMaxMasses) {
      report("noodles.count",
             std::to_string(n.count) + " noodles x " + std::to_string(n.masses_per_noodle) +
                 " masses is more than " + num(kMaxMasses) + " masses",
             "use fewer noodles or fewer masses_per_noodle");
    }
    if (s_.model.solver.integrator == sim::Integrator::kXpbd) {
      if (n.stretch_stiffness > 1.0) {
        report("noodles.stretch_stiffness",
               "with the xpbd integrator stiffness is a fraction in (0, 1], got " + num(n.stretch_stiffness),
               "use a value in (0, 1] (1 = inextensible), or a force integrator for N/m stiffness");
      }
      if (n.bend_stiffness > 1.0) {
        report("noodles.bend_stiffness",
               "with the xpbd integrator stiffness is a fraction in [0, 1], got " + num(n.bend_stiffness),
               "use a value in [0, 1], or a force integrator for N/m stiffness");
      }
    }
  }

  void timing() {
    const sim::ModelSpec& m = s_.model;
    const double frame_s = 1.0 / m.fps;
    if (m.solver.dt_s > frame_s * (1.0 + 1e-12)) {
      report("solver.dt_s", "step " + num(m.solver.dt_s) + " s is longer than one frame (1/fps = " + num(frame_s) + " s)",
             "use dt_s <= " + num(frame_s) + ", e.g. " + num(frame_s / 8.0));
    }
    if (s_.frame_count() < 1) {
      report("scene.duration_s", "duration " + num(m.duration_s) + " s at " + num(m.fps) + " fps records no frame",
             "use duration_s >= " + num(frame_s));
    }
    // steps_per_frame as sim::compile_model rounds it, in double: a tiny dt_s overflows an int.
    const double steps_per_frame = std::max(1.0, std::round(1.0 / (m.fps * m.solver.dt_s)));
    const double substeps = s_.frame_count() * steps_per_frame * m.solver.substeps;
    if (substeps > kMaxBakeSubsteps) {
      report("solver.dt_s",
             "the bake would take " + num(substeps) + " substeps (frames x steps per frame x substeps), more than " +
                 num(kMaxBakeSubsteps),
             "use a larger dt_s, fewer substeps or a shorter scene.duration_s");
    }
  }

  void tools() {
    const sim::PanSpec& pan = s_.model.pan;
    for (std::size_t i = 0; i < s_.model.tools.size(); ++i) {
      const sim::ToolSpec& t = s_.model.tools[i];
      const std::string key = "tools[" + std::to_string(i) + "]";
      if (!(t.radius_m < pan.radius_m)) {
        report(key + ".radius_m", "tool radius " + num(t.radius_m) + " m does not fit in the pan (radius " +
                                      num(pan.radius_m) + " m)",
               "use a radius below " + num(pan.radius_m) + " m");
        continue;
      }
      const double room = pan.radius_m - t.radius_m;  // farthest the tool axis may go from the pan axis
      if (t.path == sim::PathKind::kKeyframes) {
        keyframes(t, key + ".path.keyframes", room);
        continue;
      }
      const double reach = std::hypot(t.center_x_m, t.center_y_m) + t.radius_path_m;
      if (reach > room) {
        const std::string radius_key = t.path == sim::PathKind::kRandomWalk ? "bound_m" : "radius_m";
        report(key + ".path." + radius_key,
               "the path reaches " + num(reach) + " m from the pan axis; the tool leaves the pan (it must stay within " +
                   num(room) + " m = pan radius - tool radius)",
               "make |center_m| + " + radius_key + " <= " + num(room) + " m");
      }
    }
  }

  // Two chopsticks are solid: they must not overlap, nor close to less than a noodle diameter,
  // where a noodle caught between them could only be crushed (tools are infinite-mass bodies).
  // Their paths do not depend on the noodles, so the simulation's own tool moves tell exactly
  // (sim::closest_tool_approach); it needs an otherwise valid scene.
  void tools_apart() {
    if (s_.model.tools.size() < 2 || !d_.empty()) return;
    const auto model = sim::compile_model(s_.model);
    const sim::ToolApproach t = sim::closest_tool_approach(*model, s_.frame_count());
    const double D = sim::contact_distance_m(*model);
    if (!(t.gap_m < D)) return;
    const std::string a = "tools[" + std::to_string(t.a) + "]";
    const std::string b = "tools[" + std::to_string(t.b) + "]";
    report(b + ".path",
           a + " and " + b + (t.gap_m < 0.0 ? " overlap by " + num(-1e3 * t.gap_m) + " mm"
                                             : " come within " + num(1e3 * t.gap_m) + " mm of each other") +
               " at t = " + num(t.at_s) + " s (less than the contact distance " + num(1e3 * D) +
               " mm): noodles between them would be crushed",
           "move the two paths apart, keeping the chopsticks' surfaces at least " + num(1e3 * D) + " mm apart");
  }

 private:
  void keyframes(const sim::ToolSpec& t, const std::string& key, double room) {
    for (std::size_t k = 0; k < t.keyframes.size(); ++k) {
      const sim::Keyframe& f = t.keyframes[k];
      const std::string kk = key + "[" + std::to_string(k) + "]";
      if (k == 0 && f.t_s < 0.0) report(kk, "the first keyframe is at t = " + num(f.t_s) + " s", "start at t_s >= 0");
      if (k > 0 && !(f.t_s > t.keyframes[k - 1].t_s)) {
        report(kk, "keyframe time " + num(f.t_s) + " s is not after the previous one (" + num(t.keyframes[k - 1].t_s) + " s)",
               "sort keyframes by time, each later than the one before");
      }
      const double r = std::hypot(f.x_m, f.y_m);
      if (r > room) {
        report(kk, "keyframe (" + num(f.x_m) + ", " + num(f.y_m) + ") is " + num(r) +
                       " m from the pan axis; the tool leaves the pan",
               "keep keyframes within " + num(room) + " m of the pan axis (pan radius - tool radius)");
      }
    }
  }

  const Scene& s_;
  Diagnostics& d_;

 public:
  // The pan's motion: keyframes in order, windows that open before they close, and a pan never
  // thrown faster, turned faster or tilted further than kMaxPan* (each component on its own,
  // reported at its key, then all of them together, reported at pan.motion).
  void pan_motion() {
    const auto& motion = s_.model.pan.motion;
    const std::size_t before = d_.size();
    for (std::size_t i = 0; i < motion.size(); ++i) motion_component(motion[i], "pan.motion[" + std::to_string(i) + "]");
    if (d_.size() != before || motion.size() < 2) return;
    pan_bounds(s_.model.pan, "pan.motion", "the motions together");
  }

 private:
  void motion_component(const sim::PanMotion& c, const std::string& key) {
    if (c.kind == sim::PanMotionKind::kKeyframes) {
      for (std::size_t k = 0; k < c.keyframes.size(); ++k) {
        const std::string kk = key + ".keys[" + std::to_string(k) + "]";
        const double t = c.keyframes[k].t_s;
        if (k == 0 && t < 0.0) report(kk, "the first key is at t = " + num(t) + " s", "start at t_s >= 0");
        if (k > 0 && !(t > c.keyframes[k - 1].t_s))
          report(kk, "key time " + num(t) + " s is not after the previous one (" + num(c.keyframes[k - 1].t_s) + " s)",
                 "sort keys by time, each later than the one before");
      }
    } else if (!(c.stop_s > c.start_s)) {
      report(key + ".stop_s", "stop_s " + num(c.stop_s) + " s is not after start_s " + num(c.start_s) + " s",
             "use stop_s > start_s, or leave it out to move until the end");
    }
    sim::PanSpec alone = s_.model.pan;
    alone.motion = {c};
    pan_bounds(alone, key, "this motion");
  }

  // Samples the pose every millisecond over the bake and reports the first bound it exceeds.
  void pan_bounds(const sim::PanSpec& pan, const std::string& key, const std::string& what) {
    constexpr double kStep = 1e-3;
    const double end = s_.model.duration_s;
    sim::PanPose prev = sim::pan_pose(pan, 0.0);
    for (double t = kStep; t <= end + 0.5 * kStep; t += kStep) {
      const sim::PanPose now = sim::pan_pose(pan, t);
      const double speed = (now.d - prev.d).norm() / kStep;
      const double tilt = std::acos(std::clamp(now.R(2, 2), -1.0, 1.0));
      const double turn = std::acos(std::clamp(0.5 * ((prev.R.transpose() * now.R).trace() - 1.0), -1.0, 1.0)) / kStep;
      if (speed > kMaxPanSpeed_m_s || tilt > kMaxPanTilt_rad || turn > kMaxPanTurn_rad_s) {
        return report_pan_bound(key, what, t, speed, tilt, turn);
      }
      prev = now;
    }
  }

  // The message for the first bound pan_bounds found exceeded at time t (built only then: the
  // loop runs once a millisecond of the bake).
  void report_pan_bound(const std::string& key, const std::string& what, double t, double speed, double tilt,
                        double turn) {
    const std::string when = " at t = " + num(t) + " s";
    if (speed > kMaxPanSpeed_m_s) {
      return report(
          key,
          what + " moves the pan at " + num(speed) + " m/s" + when + ", faster than " + num(kMaxPanSpeed_m_s) + " m/s",
          "lower the amplitude or the frequency, or slow the keys");
    }
    if (tilt > kMaxPanTilt_rad) {
      return report(key,
                    what + " tilts the pan " + num(tilt / kDeg) + " deg" + when + ", more than " +
                        num(kMaxPanTilt_rad / kDeg) + " deg",
                    "use smaller tilts");
    }
    report(key,
           what + " turns the pan at " + num(turn) + " rad/s" + when + ", faster than " + num(kMaxPanTurn_rad_s) +
               " rad/s",
           "lower the tilt amplitude or the frequency");
  }
};

}  // namespace

void validate_scene(const Scene& scene, Diagnostics& diag) {
  Checker c(scene, diag);
  c.noodles();
  c.timing();
  c.tools();
  c.tools_apart();
  c.pan_motion();
}

}  // namespace np::bake
