// `bake simulate SCENE.yaml -o clip.h5 [--resume] [--threads N]` (bake/cli/simulate.hpp).
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <numbers>
#include <sstream>
#include <string_view>
#include <thread>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "atlas/diagnostics.hpp"
#include "atlas/interrupt.hpp"
#include "atlas/progress.hpp"
#include "atlas/staged_path.hpp"
#include "bake/cli/simulate.hpp"
#include "bake/clip/clip_io.hpp"
#include "bake/scene/scene.hpp"
#include "bake/sim/model.hpp"

namespace np::bake {
namespace {

namespace fs = std::filesystem;
constexpr const char* kGenerator = "bake 0.1.0";
/// Kinetic energy above this multiple of the scene's energy scale counts as a blow-up.
constexpr double kRunawayFactor = 100.0;

std::string num(double v) {
  std::ostringstream os;
  os.precision(4);
  os << v;
  return os.str();
}

/// Fastest a tool axis moves, m/s (an upper bound; it sets the energy scale).
double tool_speed_m_s(const sim::ToolSpec& t) {
  switch (t.path) {
    case sim::PathKind::kRandomWalk: return 2.0 * t.speed_m_s;
    case sim::PathKind::kCircle: return 2.0 * std::numbers::pi * t.radius_path_m / t.period_s;
    case sim::PathKind::kFigure8: return 4.0 * std::numbers::pi * t.radius_path_m / t.period_s;
    case sim::PathKind::kKeyframes: {
      double v = 0.0;
      for (std::size_t k = 1; k < t.keyframes.size(); ++k) {
        const sim::Keyframe& a = t.keyframes[k - 1];
        const sim::Keyframe& b = t.keyframes[k];
        v = std::max(v, std::hypot(b.x_m - a.x_m, b.y_m - a.y_m) / (b.t_s - a.t_s));
      }
      return v;
    }
  }
  return 0.0;
}

/// Energy scale of the scene, J: all noodles falling from the highest start and moving at the
/// fastest tool speed (plus the pan's) plus 1 m/s. A physical run stays far below kRunawayFactor times this.
double energy_scale_j(const sim::ModelSpec& spec, const sim::State& initial) {
  const double total_kg = spec.noodles.mass_kg * spec.noodles.count;
  double top_m = spec.pan.wall_height_m;
  for (Eigen::Index i = 0; i < initial.x.cols(); ++i) top_m = std::max(top_m, initial.x(2, i));
  double v = 1.0;
  for (const sim::ToolSpec& t : spec.tools) v = std::max(v, 1.0 + tool_speed_m_s(t));
  // A moving pan adds its own speed, up to the validated 2 m/s plus a tilt's rim speed (10 rad/s
  // at the rim of a 0.2 m pan).
  if (!spec.pan.motion.empty()) v += 2.0 + 10.0 * spec.pan.radius_m;
  return total_kg * (spec.solver.gravity_m_s2 * top_m + v * v);
}

clip::Checkpoint to_checkpoint(const sim::State& s, std::int64_t frames) {
  clip::Checkpoint cp;
  cp.frame_count = frames;
  sim::for_each_field(s, [&](const char* name, auto values) {
    clip::CheckpointField f;
    f.name = name;
    if constexpr (std::is_same_v<std::remove_const_t<typename decltype(values)::element_type>, double>) {
      f.f64.assign(values.begin(), values.end());
      f.columns = 3;
    } else {
      f.u64.assign(values.begin(), values.end());
    }
    cp.fields.push_back(std::move(f));
  });
  return cp;
}

/// Restores `s` (already shaped by initial_state) from `cp`; every field must be there with the
/// same size, else the partial clip does not belong to this model. The one exception is `calm`
/// (solver.rest's counts), which partial clips of earlier bakes lack: it stays all 0, as it is
/// in every bake without rest.
void from_checkpoint(const clip::Checkpoint& cp, sim::State& s, const std::string& partial) {
  sim::for_each_field(s, [&](const char* name, auto values) {
    const clip::CheckpointField* f = cp.find(name);
    if (f == nullptr && std::string_view(name) == "calm") return;
    using T = typename decltype(values)::element_type;
    const std::size_t have = f == nullptr ? 0 : (std::is_same_v<T, double> ? f->f64.size() : f->u64.size());
    if (f == nullptr || have != values.size()) {
      throw UserError(ExitCode::kBadInput,
                      Diagnostic{partial, 0, 0, std::string("/checkpoint/") + name,
                                 "the checkpoint does not match this scene's model",
                                 "delete the partial file and bake again without --resume"});
    }
    if constexpr (std::is_same_v<T, double>) {
      std::copy(f->f64.begin(), f->f64.end(), values.begin());
    } else {
      std::copy(f->u64.begin(), f->u64.end(), values.begin());
    }
  });
}

clip::ClipHeader header_for(const Scene& scene, const sim::Model& model) {
  clip::ClipHeader h;
  h.generator = kGenerator;
  h.scene_yaml = scene.text;
  h.seed = scene.model.seed;
  h.pan_radius_m = scene.model.pan.radius_m;
  h.wall_height_m = scene.model.pan.wall_height_m;
  h.fps = scene.model.fps;
  h.tool_radius_m = scene.model.tools.empty() ? 0.0 : scene.model.tools.front().radius_m;
  h.strand_offsets = sim::strand_offsets(model);
  h.diameter_m.assign(static_cast<std::size_t>(scene.model.noodles.count),
                      static_cast<float>(scene.model.noodles.diameter_m));
  h.tool_count = sim::tool_count(model);
  return h;
}

/// One frame's record buffers, reused across frames (no allocation per frame).
struct FrameBuffers {
  std::vector<float> positions;
  std::vector<float> tools;

  clip::FrameRecord record(const sim::Model& model, const sim::State& s, const sim::Stats& stats) {
    positions.resize(static_cast<std::size_t>(s.x.size()));
    tools.resize(static_cast<std::size_t>(s.tool.size()));
    std::transform(s.x.data(), s.x.data() + s.x.size(), positions.begin(), [](double v) { return static_cast<float>(v); });
    // Tools and positions are recorded in the world; the pan's pose says where the pan was.
    const double t = static_cast<double>(s.step) * sim::step_dt_s(model);
    const sim::PanPose pose = sim::pan_pose(model, t);
    for (Eigen::Index k = 0; k < s.tool.cols(); ++k) {
      const Eigen::Vector3d foot = pose.to_world(s.tool.col(k));
      for (int a = 0; a < 3; ++a) tools[static_cast<std::size_t>(3 * k + a)] = static_cast<float>(foot[a]);
    }
    const Eigen::Vector3d c = sim::centroid(s);
    clip::FrameRecord r;
    r.time_s = t;
    const Eigen::Quaterniond q(pose.R);
    r.pan_pose = {pose.d.x(), pose.d.y(), pose.d.z(), q.w(), q.x(), q.y(), q.z()};
    r.positions = positions;
    r.tools = tools;
    r.centroid = {static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(c.z())};
    r.contacts = stats.contacts;
    r.kinetic_energy = stats.kinetic_energy_j;
    r.max_strain = stats.max_strain;
    r.interpenetrations = stats.interpenetrations;
    return r;
  }
};

/// When a bake writes its checkpoints: after frame 0, then after each frame whose end crosses a
/// multiple of `every_s`, except the last frame (finishing writes that one). `--resume` replays
/// the same schedule, so a resumed clip's file is laid out like one baked without a stop.
struct CheckpointSchedule {
  std::int64_t frames_total = 0;
  int steps_per_frame = 1;
  double dt_s = 0.0;
  double every_s = 0.0;

  bool after(std::int64_t frames) const {
    if (frames == 1) return true;
    const double t_s = static_cast<double>((frames - 1) * steps_per_frame) * dt_s;
    const double t_prev = t_s - static_cast<double>(steps_per_frame) * dt_s;
    return std::floor(t_s / every_s) > std::floor(t_prev / every_s) && frames < frames_total;
  }
};

/// The hidden test hook NP_TEST_INTERRUPT_AFTER_FRAMES=N: behave as if SIGINT arrived once the
/// clip holds N frames (tests of interrupt and resume without racing a real signal).
/// NP_TEST_ABORT_AFTER_FRAMES=N dies on the spot (exit 137, no cleanup) like a SIGKILL would.
std::int64_t test_hook(const char* name) {
  const char* v = std::getenv(name);
  return v == nullptr ? -1 : std::atoll(v);
}

[[noreturn]] void blow_up(const Scene& scene, const sim::Model& model, const sim::Stats& stats, double t_s,
                          std::int64_t frame, double scale_j) {
  const double stable = sim::stable_dt_estimate_s(model);
  const SourcePos p = scene.where.at("solver.dt_s");
  const std::string what =
      stats.finite ? "kinetic energy ran away to " + num(stats.kinetic_energy_j) + " J (" +
                         num(stats.kinetic_energy_j / scale_j) + " x the scene's energy scale)"
                   : std::string("positions or velocities became NaN/Inf");
  const std::string integrator = integrator_name(scene.model.solver.integrator);
  throw UserError(
      ExitCode::kRuntime,
      Diagnostic{scene.file, p.line, p.column, "solver.dt_s",
                 "the simulation blew up at t = " + num(t_s) + " s (frame " + std::to_string(frame) + "): " + what +
                     "; likely cause: dt_s " + num(scene.model.solver.dt_s) + " s is too large for integrator '" +
                     integrator + "' with this stiffness and mass",
                 "use dt_s <= " + num(stable) + " s (stable estimate)" +
                     (scene.model.solver.integrator == sim::Integrator::kXpbd ? std::string(", or more substeps")
                                                                              : std::string(", or integrator: xpbd"))});
}

}  // namespace

std::string simulate_staging_path(const std::string& out) { return StagedPath::staging_path_for(out).string(); }

int run_simulate(const SimulateArgs& args, const CommonOptions& common) {
  Diagnostics diag;
  const std::optional<Scene> loaded = load_scene(args.scene, diag);
  if (!loaded) {
    // Every problem, one line each; the last one is thrown so main prints it with the exit code.
    for (std::size_t i = 0; i + 1 < diag.items().size(); ++i) std::cerr << "bake: " << format(diag.items()[i]) << '\n';
    throw UserError(ExitCode::kBadInput, diag.items().back());
  }
  const Scene& scene = *loaded;
  const fs::path out(args.out);
  require_writable_parent(out);  // exit 3 before any work
  if (fs::is_directory(out)) {
    throw UserError(ExitCode::kBadInput, Diagnostic{args.out, 0, 0, "", "is a directory, not a clip file name",
                                                    "give -o a file name such as " + (out / "clip.h5").string()});
  }

  const std::shared_ptr<const sim::Model> model_ptr = sim::compile_model(scene.model);
  const sim::Model& model = *model_ptr;
  const int threads = args.threads > 0 ? args.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  sim::Scratch scratch(model, threads);
  sim::State state = sim::initial_state(model);
  const double scale_j = energy_scale_j(scene.model, state);
  const std::int64_t frames_total = scene.frame_count();
  const int steps_per_frame = sim::steps_per_frame(model);
  const CheckpointSchedule checkpoints{frames_total, steps_per_frame, sim::step_dt_s(model),
                                       scene.output.checkpoint_every_s};

  StagedPath staged(out);
  staged.keep();  // a failed or interrupted bake leaves its partial file for --resume
  std::optional<clip::ClipWriter> writer;
  sim::Stats stats;
  FrameBuffers buffers;
  const bool can_resume = args.resume && fs::exists(staged.temp());
  if (args.resume && !can_resume && !common.quiet) {
    std::cerr << "bake: note: no partial bake of " << out.string() << " to resume; starting from the beginning\n";
  }
  if (can_resume) {
    writer.emplace(clip::ClipWriter::resume(staged.temp(), [&](std::int64_t n) { return checkpoints.after(n); }));
    if (writer->header().scene_yaml != scene.text) {
      writer->close();
      throw UserError(ExitCode::kBadInput,
                      Diagnostic{args.scene, 0, 0, "",
                                 "the scene differs from the one the partial clip " + staged.temp().string() +
                                     " was started with",
                                 "restore that scene, or bake again without --resume"});
    }
    from_checkpoint(*writer->resumed_checkpoint(), state, staged.temp().string());
  } else {
    writer.emplace(clip::ClipWriter::create(staged.temp(), header_for(scene, model)));
    writer->append(buffers.record(model, state, stats));  // frame 0: the initial state
    writer->write_checkpoint(to_checkpoint(state, writer->frame_count()));
  }

  Progress progress("simulate", frames_total, common.progress_mode());
  progress.update(writer->frame_count());
  const std::int64_t hook = test_hook("NP_TEST_INTERRUPT_AFTER_FRAMES");
  const std::int64_t abort_hook = test_hook("NP_TEST_ABORT_AFTER_FRAMES");
  sim::State frame_start = state;  // the state at the last frame boundary (what an interrupt saves)
  bool interrupted = false;
  while (writer->frame_count() < frames_total) {
    frame_start = state;
    for (int s = 0; s < steps_per_frame && !interrupted; ++s) {
      sim::step(model, state, scratch, stats,
                s + 1 == steps_per_frame ? sim::StatsDetail::kAll : sim::StatsDetail::kCheap);
      interrupted = interrupt_requested();
    }
    if (interrupted) break;
    const double t_s = static_cast<double>(state.step) * sim::step_dt_s(model);
    if (!stats.finite || !(stats.kinetic_energy_j <= kRunawayFactor * scale_j)) {
      writer->close();
      staged.discard();  // a blown-up bake cannot be resumed into anything useful
      blow_up(scene, model, stats, t_s, writer->frame_count(), scale_j);
    }
    writer->append(buffers.record(model, state, stats));
    if (checkpoints.after(writer->frame_count())) {
      writer->write_checkpoint(to_checkpoint(state, writer->frame_count()));
      progress.event("checkpoint", {{"frame", writer->frame_count()}, {"time_s", t_s}});
    }
    progress.update(writer->frame_count());
    if (hook >= 0 && writer->frame_count() >= hook) request_interrupt();
    if (abort_hook >= 0 && writer->frame_count() >= abort_hook) std::_Exit(137);
    interrupted = interrupt_requested();
  }

  if (interrupted) {
    if (frame_start.step != state.step && writer->frame_count() > 0) state = frame_start;
    writer->write_checkpoint(to_checkpoint(state, writer->frame_count()));
    writer->close();
    progress.event("interrupted", {{"frame", writer->frame_count()}, {"partial", staged.temp().string()}});
    std::cerr << "bake: interrupted at frame " << writer->frame_count() << " of " << frames_total
              << "; checkpoint written to " << staged.temp().string() << " (continue with: bake simulate "
              << args.scene << " -o " << args.out << " --resume)\n";
    return to_int(ExitCode::kInterrupted);
  }

  writer->write_checkpoint(to_checkpoint(state, writer->frame_count()));
  const clip::ClipHeader header = writer->header();
  writer->finalize();
  progress.finish();

  // The sidecar references the final file name; it is written after the clip is in place.
  std::vector<double> times(static_cast<std::size_t>(frames_total));
  for (std::int64_t f = 0; f < frames_total; ++f) {
    times[static_cast<std::size_t>(f)] = static_cast<double>(f * steps_per_frame) * sim::step_dt_s(model);
  }
  staged.commit();
  fs::path xmf = out;
  xmf.replace_extension(".xmf");
  StagedPath staged_xmf(xmf);
  clip::write_xdmf(staged_xmf.temp(), out.filename().string(), header, times);
  staged_xmf.commit();

  const double wall_s = progress.elapsed_s();
  progress.event("done", {{"clip", out.string()}, {"frames", frames_total}, {"masses", sim::mass_count(model)},
                          {"wall_s", wall_s}});
  if (!common.quiet && common.progress_mode() != ProgressMode::kJson) {
    std::cout << "bake: wrote " << out.string() << ": " << frames_total << " frames of " << sim::mass_count(model)
              << " masses (" << scene.model.noodles.count << " noodles), " << sim::tool_count(model) << " tools, "
              << num(scene.model.duration_s) << " s simulated in " << num(wall_s) << " s\n";
  }
  return to_int(ExitCode::kOk);
}

void add_simulate_command(CLI::App& app, CommonOptions& common, CommandTable& table) {
  auto args = std::make_shared<SimulateArgs>();
  CLI::App* sub = app.add_subcommand("simulate", "Simulate a scene into a clip (HDF5) with an XDMF sidecar");
  sub->add_option("scene", args->scene, "Scene file (YAML, see docs/scene.md)")->required();
  sub->add_option("-o,--out", args->out, "Clip to write, e.g. clip.h5 (written when complete; a sidecar .xmf next to it)")
      ->required();
  sub->add_flag("--resume", args->resume, "Continue the partial clip a killed or interrupted bake of -o left behind");
  sub->add_option("--threads", args->threads, "Worker threads (0 = all cores); the clip is identical for any value")
      ->check(CLI::Range(0, 256))
      ->capture_default_str();
  add_common_options(*sub, common);
  table[sub] = [args, &common] { return run_simulate(*args, common); };
}

}  // namespace np::bake
