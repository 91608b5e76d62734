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

namespace np::bake {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using Clock = std::chrono::steady_clock;

constexpr const char* kStampFile = "render.json";

enum class Work { kNone, kRender, kSimulate };

/// What one clip needs, decided before any work.
struct ClipPlan {
  Work work = Work::kSimulate;
  bool resume = false;  ///< a partial clip.h5 of the same scene is there
  long long resume_frame = 0;
  std::string reason;  ///< why it is (not) baked, for the progress line
};

/// The render options an atlas was made with, resolved against the scene (render.json).
json render_stamp(const SetClipSpec& c, const Scene& scene, int frames) {
  return json{{"first_frame", c.render.first_frame},
              {"frame_count", frames},
              {"frame_size_px", c.render.frame_size_px.value_or(scene.render.frame_size_px)},
              {"supersample", c.render.supersample.value_or(scene.render.supersample)},
              {"png_compression", c.render.png_compression}};
}

std::optional<json> read_json(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) return std::nullopt;
  try {
    return json::parse(in);
  } catch (const json::exception&) {
    return std::nullopt;
  }
}

/// Looks at a partial clip.h5: resumable when it holds this scene, else it is removed.
void plan_resume(const fs::path& clip_path, const Scene& scene, ClipPlan& plan) {
  const fs::path partial = StagedPath::staging_path_for(clip_path);
  std::error_code ec;
  if (!fs::exists(partial, ec)) return;
  try {
    clip::ClipWriter w = clip::ClipWriter::resume(partial);
    plan.resume = w.header().scene_yaml == scene.text;
    plan.resume_frame = w.frame_count();
    w.close();
  } catch (const UserError&) {
    plan.resume = false;
  }
  if (!plan.resume) fs::remove(partial, ec);  // another scene's (or a damaged) partial bake
}

ClipPlan plan_clip(const fs::path& dir, const SetClipSpec& c, const Scene& scene, int frames) {
  ClipPlan plan;
  const fs::path clip_path = dir / "clip.h5";
  std::error_code ec;
  if (!fs::exists(clip_path, ec)) {
    plan.reason = "not baked yet";
  } else {
    try {
      plan.work = clip::read_clip(clip_path.string()).scene_yaml == scene.text ? Work::kRender : Work::kSimulate;
      plan.reason = plan.work == Work::kSimulate ? "the scene changed" : "";
    } catch (const UserError&) {
      plan.reason = "clip.h5 is incomplete";
    }
  }
  if (plan.work == Work::kSimulate) {
    plan_resume(clip_path, scene, plan);
    return plan;
  }
  Diagnostics diag;
  const std::optional<atlas::Manifest> m = atlas::read_manifest(dir / "atlas", diag);
  const std::optional<json> stamp = read_json(dir / kStampFile);
  if (!m) {
    plan.reason = "no atlas yet";
  } else if (m->source_sha256 != render::sha256_file(clip_path)) {
    plan.reason = "the atlas is of another clip.h5";
  } else if (!stamp || *stamp != render_stamp(c, scene, frames)) {
    plan.reason = "the render options changed";
  } else {
    plan.work = Work::kNone;
    plan.reason = "complete";
  }
  return plan;
}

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
  StagedPath staged(dir / kStampFile);
  {
    std::ofstream o(staged.temp(), std::ios::binary);
    o << stamp.dump(1) << '\n';
    if (!o.flush())
      fail_io((dir / kStampFile).string(), "cannot write the render stamp", "check free space and permissions");
  }
  staged.commit();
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
    const int rc = run.simulate(c.scene_path.string(), (dir / "clip.h5").string(), plan.resume, run.threads_per_clip);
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

// Clips are taken in set order from a shared counter: which worker bakes a clip changes
// nothing in its files, so this needs no fixed assignment.
void worker(SetRun& run) {
  for (;;) {
    const std::size_t i = run.next.fetch_add(1);
    if (i >= run.plans.size() || interrupt_requested()) return;
    if (run.plans[i].work == Work::kNone) continue;
    try {
      if (!bake_clip(run, i)) {
        const std::lock_guard<std::mutex> lock(run.mu);
        run.interrupted = true;
        return;
      }
    } catch (const UserError& e) {
      fail(run, e);
      return;
    } catch (const std::exception& e) {  // out of memory, say: still one line and the others stop
      fail(run, UserError(ExitCode::kRuntime, "error: clip '" + run.set.set.clips[i].name + "': " + e.what()));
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

LoadedSet load_or_throw(const std::string& file) {
  Diagnostics diag;
  std::optional<LoadedSet> ls = load_set(file, diag);
  if (!ls) {
    // Every problem, one line each; the last one is thrown so main prints it with the exit code.
    for (std::size_t i = 0; i + 1 < diag.items().size(); ++i) std::cerr << "bake: " << format(diag.items()[i]) << '\n';
    throw UserError(ExitCode::kBadInput, diag.items().back());
  }
  return std::move(*ls);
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

}  // namespace

int bake_set(const SetBakeOptions& options, const SimulateFn& simulate, std::ostream& summary) {
  const Clock::time_point t0 = Clock::now();
  const LoadedSet ls = load_or_throw(options.set_file);
  const fs::path out = fs::absolute(options.out);
  std::error_code ec;
  if (!fs::is_directory(out, ec)) {
    require_writable_parent(out);
    fs::create_directories(out, ec);
    if (ec) fail_io(options.out, "cannot create the output directory: " + ec.message(), "check permissions");
  }
  SetRun run{ls, out, simulate, {}, 1, Reporter(options.progress), {}, {}, {}, false};
  int pending = 0;
  for (std::size_t i = 0; i < ls.set.clips.size(); ++i) {
    run.plans.push_back(plan_clip(out / ls.set.clips[i].name, ls.set.clips[i], ls.scenes[i], ls.atlas_frames[i]));
    const ClipPlan& p = run.plans.back();
    pending += p.work != Work::kNone ? 1 : 0;
    run.reporter.state(ls.set.clips[i].name, p.work == Work::kNone ? "complete" : "pending",
                       p.work == Work::kNone ? "complete, not baked again" : "to bake (" + p.reason + ")",
                       {{"reason", p.reason}});
  }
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
  const Clock::time_point tt = Clock::now();
  atlas::SetManifest m = set_manifest(ls, out, cross_transitions(ls, out, threads));
  const double transitions_s = seconds_since(tt);
  atlas::write_set_manifest(m, out);
  run.reporter.event("done", {{"set", (out / atlas::kSetManifestFile).string()},
                              {"clips", m.clips.size()},
                              {"baked", pending},
                              {"transitions", m.transitions.size()},
                              {"bake_s", bake_s},
                              {"transitions_s", transitions_s},
                              {"wall_s", seconds_since(t0)}});
  if (!options.quiet && options.progress != ProgressMode::kJson) {
    summary << "bake: wrote " << (out / atlas::kSetManifestFile).string() << ": " << m.clips.size() << " clips ("
            << pending << " baked in " << fixed(bake_s, 1) << " s, " << jobs << " at a time), " << m.transitions.size()
            << " cross-clip transitions found in " << fixed(transitions_s, 2) << " s\n";
  }
  return to_int(ExitCode::kOk);
}

}  // namespace np::bake
