// `bake set`: plan (which clips are complete), bake the rest in parallel, then the cross-clip
// transitions and set.json. The per-clip work reuses `bake simulate` (passed in) and
// render::run_render unchanged, so a set's clip is byte-for-byte what `bake run` would make.
#include "bake/set/set_bake.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "atlas/diagnostics.hpp"
#include "atlas/interrupt.hpp"
#include "atlas/manifest_io.hpp"
#include "atlas/set_manifest.hpp"
#include "atlas/staged_path.hpp"
#include "bake/clip/clip_io.hpp"
#include "bake/render/render_job.hpp"
#include "bake/render/set_transitions.hpp"
#include "bake/render/sha256.hpp"
#include "bake/set/set_file.hpp"
#include "bake/set/set_plan.hpp"
#include "bake/set/set_state.hpp"

namespace np::bake {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

/// Clip state lines: one line each on stderr (bar), JSON events on stdout (json), or nothing.
class Reporter {
 public:
  explicit Reporter(ProgressMode mode) : mode_(mode) {}
  void state(const std::string& clip, const std::string& state, const std::string& text, json fields = json::object()) {
    const std::lock_guard<std::mutex> lock(mu_);
    if (mode_ == ProgressMode::kJson) {
      fields["event"] = "clip";
      fields["clip"] = clip;
      fields["state"] = state;
      std::cout << fields.dump() << '\n' << std::flush;
    } else if (mode_ == ProgressMode::kBar) {
      std::cerr << "bake set: " << clip << ": " << text << '\n';
    }
  }
  void event(const std::string& name, json fields) {
    const std::lock_guard<std::mutex> lock(mu_);
    fields["event"] = name;
    if (mode_ == ProgressMode::kJson) std::cout << fields.dump() << '\n' << std::flush;
  }

 private:
  ProgressMode mode_;
  std::mutex mu_;
};

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string fixed(double v, int digits) {
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(digits);
  os << v;
  return os.str();
}

/// Everything the workers share.
struct SetRun {
  const LoadedSet& set;
  const fs::path out;
  const SimulateFn& simulate;
  std::vector<ClipPlan> plans;
  int threads_per_clip = 1;
  Reporter reporter;
  std::atomic<std::size_t> next{0};
  std::mutex mu;
  std::optional<UserError> failure;  ///< the first clip that failed
  bool interrupted = false;
};

void write_stamp(const fs::path& dir, const json& stamp) {
  write_text_file(dir / kRenderStampFile, stamp.dump(1) + "\n", "the render stamp");
}

/// The scene file a clip is simulated from: a sweep's clip gets its generated scene written
/// beside its outputs (so it can be read and baked by hand), any other clip its own file.
fs::path scene_file_for(const SetClipSpec& c, const fs::path& dir) {
  if (c.generated_scene.empty()) return c.scene_path;
  const fs::path p = dir / "scene.yaml";
  std::ifstream in(p, std::ios::binary);
  const std::string old((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (old != c.generated_scene) write_text_file(p, c.generated_scene, "the sweep's scene");
  return p;
}

/// Simulates (if needed) and renders clip i; false when interrupted.
bool bake_clip(SetRun& run, std::size_t i) {
  const SetClipSpec& c = run.set.set.clips[i];
  const Scene& scene = run.set.scenes[i];
  const ClipPlan& plan = run.plans[i];
  const fs::path dir = run.out / c.name;
  fs::create_directories(dir);
  const Clock::time_point t0 = Clock::now();
  if (plan.work == Work::kSimulate) {
    run.reporter.state(
        c.name, "simulating",
        plan.resume ? "simulating (resuming at frame " + std::to_string(plan.resume_frame) + ")" : "simulating",
        {{"resume_frame", plan.resume ? plan.resume_frame : 0}, {"threads", run.threads_per_clip}});
    const int rc =
        run.simulate(scene_file_for(c, dir).string(), (dir / "clip.h5").string(), plan.resume, run.threads_per_clip);
    if (rc == to_int(ExitCode::kInterrupted)) return false;
    if (rc != to_int(ExitCode::kOk))
      throw UserError(static_cast<ExitCode>(rc), c.where + ": simulating clip '" + c.name + "' failed");
  }
  const double sim_s = seconds_since(t0);
  run.reporter.state(c.name, "rendering", "rendering", {{"simulate_s", sim_s}});
  render::RenderJob job;
  job.clip = (dir / "clip.h5").string();
  job.out = (dir / "atlas").string();
  job.frame_size_px = c.render.frame_size_px;
  job.supersample = c.render.supersample;
  job.png_compression = c.render.png_compression;
  job.first_frame = c.render.first_frame;
  job.frame_count = c.render.frame_count;
  job.threads = run.threads_per_clip;
  std::ostringstream quiet_summary;
  render::run_render(job, ProgressMode::kNone, true, quiet_summary);
  write_stamp(dir, render_stamp(c, scene, run.set.atlas_frames[i]));
  const double total_s = seconds_since(t0);
  run.reporter.state(c.name, "done",
                     "done in " + fixed(total_s, 1) + " s (simulate " + fixed(sim_s, 1) + " s, render " +
                         fixed(total_s - sim_s, 1) + " s)",
                     {{"simulate_s", sim_s}, {"render_s", total_s - sim_s}});
  return true;
}

void fail(SetRun& run, const UserError& e) {
  const std::lock_guard<std::mutex> lock(run.mu);
  if (e.code() == ExitCode::kInterrupted) {
    run.interrupted = true;
  } else if (!run.failure) {
    run.failure = e;
    request_interrupt();  // the other clips stop at their next frame and keep a checkpoint
  }
}

/// Leaves the failed bake's one-line error where `bake set --status` finds it.
void record_failure(const fs::path& dir, const UserError& e) {
  ClipRunRecord r =
      this_process_record(e.code() == ExitCode::kInterrupted ? ClipRunState::kInterrupted : ClipRunState::kFailed);
  r.error = e.what();
  r.exit_code = to_int(e.code());
  try {
    write_clip_record(dir, r);
  } catch (const UserError&) {  // a full disk: the error itself still reaches the terminal
  }
}

// Clips are taken in set order from a shared counter: which worker bakes a clip changes
// nothing in its files, so this needs no fixed assignment.
void worker(SetRun& run) {
  for (;;) {
    const std::size_t i = run.next.fetch_add(1);
    if (i >= run.plans.size() || interrupt_requested()) return;
    if (run.plans[i].work == Work::kNone) continue;
    const fs::path dir = run.out / run.set.set.clips[i].name;
    try {
      fs::create_directories(dir);
      write_clip_record(dir, this_process_record(ClipRunState::kRunning));
      if (!bake_clip(run, i)) {
        write_clip_record(dir, this_process_record(ClipRunState::kInterrupted));
        const std::lock_guard<std::mutex> lock(run.mu);
        run.interrupted = true;
        return;
      }
      clear_clip_record(dir);
    } catch (const UserError& e) {
      record_failure(dir, e);
      fail(run, e);
      return;
    } catch (const std::exception& e) {  // out of memory, say: still one line and the others stop
      const UserError u(ExitCode::kRuntime, "error: clip '" + run.set.set.clips[i].name + "': " + e.what());
      record_failure(dir, u);
      fail(run, u);
      return;
    }
  }
}

int default_jobs() { return std::max(1, static_cast<int>(std::thread::hardware_concurrency()) / 2); }
int all_threads() { return std::max(1, static_cast<int>(std::thread::hardware_concurrency())); }

/// Reads every clip's atlas frames (pan frame, centroid-relative) and searches them.
std::vector<atlas::SetTransition> cross_transitions(const LoadedSet& ls, const fs::path& out, int threads) {
  std::vector<render::SetClipFeatures> features;
  for (std::size_t i = 0; i < ls.set.clips.size(); ++i) {
    if (interrupt_requested())
      throw UserError(ExitCode::kInterrupted,
                      "set interrupted before the transitions; run the same bake set again to finish it");
    const clip::Clip c = clip::read_clip((out / ls.set.clips[i].name / "clip.h5").string());
    features.push_back(render::set_clip_features(c, ls.set.clips[i].render.first_frame, ls.atlas_frames[i]));
  }
  std::vector<atlas::SetTransition> t = render::find_set_transitions(features, ls.set.transitions, threads);
  if (interrupt_requested())
    throw UserError(ExitCode::kInterrupted,
                    "set interrupted during the transitions; run the same bake set again to finish it");
  if (t.size() > static_cast<std::size_t>(atlas::kMaxSetTransitions)) {
    const SourcePos p = ls.set.where.at("transitions");
    throw UserError(ExitCode::kBadInput,
                    Diagnostic{ls.set.file, p.line, p.column, "transitions",
                               std::to_string(t.size()) + " transitions exceed set.json's limit of " +
                                   std::to_string(atlas::kMaxSetTransitions),
                               "lower transitions.max_cost or per_frame, or set per_pair"});
  }
  return t;
}

atlas::SetManifest set_manifest(const LoadedSet& ls, const fs::path& out,
                                std::vector<atlas::SetTransition> transitions) {
  atlas::SetManifest m;
  m.name = ls.set.name;
  for (const SetClipSpec& c : ls.set.clips) {
    const atlas::Manifest a = atlas::load_manifest(out / c.name / "atlas");
    m.clips.push_back({c.name, c.name + "/atlas", c.name + "/clip.h5", a.frame_count, a.fps, c.motion});
  }
  m.transitions = std::move(transitions);
  return m;
}

/// Bakes the clips that need it, `jobs` at a time; returns false when interrupted.
bool bake_clips(SetRun& run, int jobs) {
  std::vector<std::thread> pool;
  for (int j = 1; j < jobs; ++j) pool.emplace_back(worker, std::ref(run));
  worker(run);
  for (std::thread& t : pool) t.join();
  if (run.failure) throw *run.failure;
  return !run.interrupted && !interrupt_requested();
}

std::size_t clip_index(const LoadedSet& ls, const std::string& name) {
  for (std::size_t i = 0; i < ls.set.clips.size(); ++i) {
    if (ls.set.clips[i].name == name) return i;
  }
  std::string names;
  for (const SetClipSpec& c : ls.set.clips) names += (names.empty() ? "" : ", ") + c.name;
  throw UserError(ExitCode::kBadInput,
                  Diagnostic{"", 0, 0, "--clip", "the set " + ls.set.file + " has no clip '" + name + "'",
                             "name one of its clips: " + names});
}

/// Plans every clip (only `only` when it is not empty); returns how many need work.
int plan_clips(SetRun& run, const std::string& only) {
  const LoadedSet& ls = run.set;
  const std::size_t pick = only.empty() ? 0 : clip_index(ls, only);
  int pending = 0;
  for (std::size_t i = 0; i < ls.set.clips.size(); ++i) {
    if (!only.empty() && i != pick) {
      run.plans.push_back(ClipPlan{Work::kNone, false, false, 0, "not asked for"});
      continue;
    }
    run.plans.push_back(
        plan_clip(run.out / ls.set.clips[i].name, ls.set.clips[i], ls.scenes[i], ls.atlas_frames[i], true));
    const ClipPlan& p = run.plans.back();
    pending += p.work != Work::kNone ? 1 : 0;
    run.reporter.state(ls.set.clips[i].name, p.work == Work::kNone ? "complete" : "pending",
                       p.work == Work::kNone ? "complete, not baked again" : "to bake (" + p.reason + ")",
                       {{"reason", p.reason}});
  }
  return pending;
}

/// The clips that are not complete, as one line for an error ("a (not baked yet), b (...)").
std::string incomplete_clips(const LoadedSet& ls, const fs::path& out) {
  std::string text;
  for (std::size_t i = 0; i < ls.set.clips.size(); ++i) {
    const SetClipSpec& c = ls.set.clips[i];
    const ClipPlan p = plan_clip(out / c.name, c, ls.scenes[i], ls.atlas_frames[i], false);
    if (p.work == Work::kNone) continue;
    const std::optional<ClipRunRecord> r = read_clip_record(out / c.name);
    const std::string why = r && r->state == ClipRunState::kFailed ? "failed: " + r->error : p.reason;
    text += (text.empty() ? "" : "; ") + c.name + " (" + why + ")";
  }
  return text;
}

/// How the clips of a run were baked, for the summary.
struct BakeFigures {
  Clock::time_point t0;
  int pending = 0;  ///< clips baked
  int jobs = 1;     ///< at a time
  double bake_s = 0.0;
};

/// The transitions and set.json, once every clip is complete.
int finish_set(const LoadedSet& ls, const fs::path& out, const SetBakeOptions& options, Reporter& reporter,
               const BakeFigures& f, std::ostream& summary) {
  const Clock::time_point tt = Clock::now();
  const int threads = options.threads > 0 ? options.threads : all_threads();
  atlas::SetManifest m = set_manifest(ls, out, cross_transitions(ls, out, threads));
  const double transitions_s = seconds_since(tt);
  atlas::write_set_manifest(m, out);
  reporter.event("done", {{"set", (out / atlas::kSetManifestFile).string()},
                          {"clips", m.clips.size()},
                          {"baked", f.pending},
                          {"transitions", m.transitions.size()},
                          {"bake_s", f.bake_s},
                          {"transitions_s", transitions_s},
                          {"wall_s", seconds_since(f.t0)}});
  if (!options.quiet && options.progress != ProgressMode::kJson) {
    summary << "bake: wrote " << (out / atlas::kSetManifestFile).string() << ": " << m.clips.size() << " clips ("
            << f.pending << " baked in " << fixed(f.bake_s, 1) << " s, " << f.jobs << " at a time), "
            << m.transitions.size() << " cross-clip transitions found in " << fixed(transitions_s, 2) << " s\n";
  }
  return to_int(ExitCode::kOk);
}

/// `--manifest-only`: the final job of a Slurm run, which fails clearly if any clip is missing.
int manifest_only(const LoadedSet& ls, const fs::path& out, const SetBakeOptions& options, std::ostream& summary) {
  Reporter reporter(options.progress);
  const std::string missing = incomplete_clips(ls, out);
  if (!missing.empty()) {
    throw UserError(ExitCode::kRuntime,
                    "error: " + options.out + ": set.json not written, clips not complete: " + missing +
                        " (fix: see bake set --status " + options.out + ", then run the same bake set again)");
  }
  return finish_set(ls, out, options, reporter, BakeFigures{Clock::now(), 0, 1, 0.0}, summary);
}

}  // namespace

LoadedSet load_set_or_throw(const std::string& file) {
  Diagnostics diag;
  std::optional<LoadedSet> ls = load_set(file, diag);
  if (!ls) {
    // Every problem, one line each; the last one is thrown so main prints it with the exit code.
    for (std::size_t i = 0; i + 1 < diag.items().size(); ++i) std::cerr << "bake: " << format(diag.items()[i]) << '\n';
    throw UserError(ExitCode::kBadInput, diag.items().back());
  }
  return std::move(*ls);
}

fs::path prepare_set_out_dir(const std::string& given, const std::string& set_file, bool record) {
  const fs::path out = fs::absolute(given);
  std::error_code ec;
  if (!fs::is_directory(out, ec)) {
    require_writable_parent(out);
    fs::create_directories(out, ec);
    if (ec) fail_io(given, "cannot create the output directory: " + ec.message(), "check permissions");
  }
  if (!record) return out;
  // Keeps the Slurm job ids of an earlier submission: --status still wants them.
  SetRunRecord r = read_set_record(out).value_or(SetRunRecord{});
  r.set_file = fs::absolute(set_file).lexically_normal().string();
  write_set_record(out, r);
  return out;
}

int bake_set(const SetBakeOptions& options, const SimulateFn& simulate, std::ostream& summary) {
  const Clock::time_point t0 = Clock::now();
  const LoadedSet ls = load_set_or_throw(options.set_file);
  if (!options.only_clip.empty()) clip_index(ls, options.only_clip);  // a bad name creates nothing
  // Slurm tasks run side by side in one OUTDIR: only a whole bake (or the submission) records it.
  const bool whole = options.only_clip.empty() && !options.manifest_only;
  const fs::path out = prepare_set_out_dir(options.out, options.set_file, whole);
  if (options.manifest_only) return manifest_only(ls, out, options, summary);
  SetRun run{ls, out, simulate, {}, 1, Reporter(options.progress), {}, {}, {}, false};
  const int pending = plan_clips(run, options.only_clip);
  std::error_code ec;
  // A set.json must never describe atlases that are about to change.
  if (pending > 0) fs::remove(out / atlas::kSetManifestFile, ec);
  const int jobs = std::clamp(options.jobs > 0 ? options.jobs : default_jobs(), 1, std::max(1, pending));
  const int threads = options.threads > 0 ? options.threads : all_threads();
  run.threads_per_clip = std::max(1, threads / jobs);
  run.reporter.event("plan", {{"clips", ls.set.clips.size()},
                              {"to_bake", pending},
                              {"jobs", jobs},
                              {"threads_per_clip", run.threads_per_clip}});
  const double bake_t0 = seconds_since(t0);
  if (!bake_clips(run, jobs)) {
    std::cerr << "bake: set interrupted; finished clips and checkpoints are kept (continue with: bake set "
              << options.set_file << " -o " << options.out << ")\n";
    return to_int(ExitCode::kInterrupted);
  }
  const double bake_s = seconds_since(t0) - bake_t0;
  if (!options.only_clip.empty()) {
    run.reporter.event("done", {{"clip", options.only_clip}, {"baked", pending}, {"wall_s", seconds_since(t0)}});
    if (!options.quiet && options.progress != ProgressMode::kJson)
      summary << "bake: clip '" << options.only_clip << "' of " << ls.set.file << " is complete (" << fixed(bake_s, 1)
              << " s); set.json is written once every clip is\n";
    return to_int(ExitCode::kOk);
  }
  return finish_set(ls, out, options, run.reporter, BakeFigures{t0, pending, jobs, bake_s}, summary);
}

}  // namespace np::bake
