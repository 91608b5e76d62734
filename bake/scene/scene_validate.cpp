// Step 3 of scene loading: checks that involve more than one key. Each problem is reported at
// the place of the key the user should change.
#include <cmath>
#include <sstream>

#include "bake/scene/scene.hpp"
#include "bake/sim/model.hpp"

namespace np::bake {
namespace {

constexpr double kMaxMasses = 50'000'000.0;  // far beyond any useful bake; keeps int32 offsets safe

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
};

}  // namespace

void validate_scene(const Scene& scene, Diagnostics& diag) {
  Checker c(scene, diag);
  c.noodles();
  c.timing();
  c.tools();
  c.tools_apart();
}

}  // namespace np::bake
