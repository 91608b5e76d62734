// `bake set --status` (bake/set/set_status.hpp).
#include "bake/set/set_status.hpp"

#include <iostream>
#include <optional>

#include <nlohmann/json.hpp>

#include "atlas/diagnostics.hpp"
#include "atlas/set_manifest.hpp"
#include "bake/set/set_bake.hpp"
#include "bake/set/set_plan.hpp"
#include "bake/set/set_state.hpp"

namespace np::bake {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string where_it_ran(const ClipRunRecord& r) {
  std::string s = "host " + (r.host.empty() ? std::string("?") : r.host) + ", pid " + std::to_string(r.pid);
  if (!r.slurm_job.empty()) s += ", Slurm task " + r.slurm_job;
  return s + (r.started_utc.empty() ? "" : ", started " + r.started_utc);
}

/// A clip with no live bake: complete, or what its record and files say.
ClipStatus settled_status(const LoadedSet& ls, std::size_t i, const fs::path& dir,
                          const std::optional<ClipRunRecord>& r) {
  const SetClipSpec& c = ls.set.clips[i];
  ClipStatus st{c.name, ClipStatusKind::kMissing, "", ""};
  const ClipPlan p = plan_clip(dir, c, ls.scenes[i], ls.atlas_frames[i], false);
  const std::string resumes = p.partial ? "; a rerun resumes its checkpoint" : "";
  if (p.work == Work::kNone) {
    st.kind = ClipStatusKind::kComplete;
  } else if (r && r->state == ClipRunState::kFailed) {
    st.kind = ClipStatusKind::kFailed;
    st.detail = r->error + " (exit " + std::to_string(r->exit_code) + "; " + where_it_ran(*r) + ")";
  } else if (r && r->state == ClipRunState::kInterrupted) {
    st.kind = ClipStatusKind::kInterrupted;
    st.detail = "stopped by a signal (" + where_it_ran(*r) + ")" + resumes;
  } else if (r) {  // a running record whose process is gone: killed, or its node failed
    st.kind = ClipStatusKind::kFailed;
    st.detail = "the bake that ran it ended without finishing (" + where_it_ran(*r) + "): killed?" + resumes;
  } else {
    st.detail = p.reason + resumes;
  }
  return st;
}

}  // namespace

const char* status_name(ClipStatusKind k) {
  switch (k) {
    case ClipStatusKind::kComplete: return "complete";
    case ClipStatusKind::kRunning: return "running";
    case ClipStatusKind::kFailed: return "failed";
    case ClipStatusKind::kInterrupted: return "interrupted";
    case ClipStatusKind::kMissing: return "missing";
  }
  return "missing";
}

SetStatus set_status(const LoadedSet& ls, const fs::path& out) {
  SetStatus s;
  s.set_file = ls.set.file;
  for (std::size_t i = 0; i < ls.set.clips.size(); ++i) {
    const fs::path dir = out / ls.set.clips[i].name;
    const std::optional<ClipRunRecord> r = read_clip_record(dir);
    ClipStatus st;
    if (r && r->state == ClipRunState::kRunning && record_alive(*r)) {
      st = ClipStatus{ls.set.clips[i].name, ClipStatusKind::kRunning, where_it_ran(*r), ""};
    } else {
      st = settled_status(ls, i, dir, r);
    }
    std::error_code ec;
    const fs::path log = out / "logs" / (st.name + ".log");
    if (fs::is_regular_file(log, ec)) st.log = log.string();
    s.clips.push_back(std::move(st));
  }
  std::error_code ec;
  s.manifest = fs::is_regular_file(out / atlas::kSetManifestFile, ec);
  if (const std::optional<SetRunRecord> rec = read_set_record(out)) {
    s.array_job = rec->array_job;
    s.manifest_job = rec->manifest_job;
  }
  return s;
}

void print_status(const SetStatus& s, ProgressMode mode, std::ostream& os) {
  int complete = 0;
  for (const ClipStatus& c : s.clips) {
    complete += c.kind == ClipStatusKind::kComplete ? 1 : 0;
    if (mode == ProgressMode::kJson) {
      json j{{"event", "clip"}, {"clip", c.name}, {"state", status_name(c.kind)}};
      if (!c.detail.empty()) j["detail"] = c.detail;
      if (!c.log.empty()) j["log"] = c.log;
      os << j.dump() << '\n';
    } else {
      os << c.name << ": " << status_name(c.kind) << (c.detail.empty() ? "" : ": " + c.detail)
         << (c.log.empty() || c.kind == ClipStatusKind::kComplete ? "" : " (log: " + c.log + ")") << '\n';
    }
  }
  const std::string jobs =
      s.array_job.empty() ? "" : "Slurm jobs " + s.array_job + " (clips), " + s.manifest_job + " (set.json)";
  if (mode == ProgressMode::kJson) {
    json j{{"event", "status"},
           {"set", s.set_file},
           {"clips", s.clips.size()},
           {"complete", complete},
           {"set_json", s.manifest}};
    if (!s.array_job.empty()) j["slurm"] = {{"array_job", s.array_job}, {"manifest_job", s.manifest_job}};
    os << j.dump() << '\n';
    return;
  }
  os << s.set_file << ": " << complete << " of " << s.clips.size() << " clips complete; set.json "
     << (s.manifest ? "written" : "not written") << (jobs.empty() ? "" : "; last submission: " + jobs) << '\n';
}

int run_set_status(const std::string& set_file, const std::string& out, ProgressMode mode, std::ostream& os) {
  std::string file = set_file;
  if (file.empty()) {
    const std::optional<SetRunRecord> r = read_set_record(out);
    if (!r || r->set_file.empty()) {
      throw UserError(ExitCode::kBadInput,
                      Diagnostic{(fs::path(out) / kSetRunFile).string(), 0, 0, "",
                                 "no bake set has run into this directory, so it names no set file",
                                 "give the set file: bake set SET.yaml -o " + out + " --status"});
    }
    file = r->set_file;
  }
  const LoadedSet ls = load_set_or_throw(file);
  print_status(set_status(ls, fs::absolute(out)), mode, os);
  return to_int(ExitCode::kOk);
}

}  // namespace np::bake
