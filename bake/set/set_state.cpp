// The per-clip and per-directory records of a set bake (bake/set/set_state.hpp).
#include "bake/set/set_state.hpp"

#include <signal.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdlib>
#include <ctime>
#include <fstream>

#include <nlohmann/json.hpp>

#include "atlas/diagnostics.hpp"
#include "atlas/staged_path.hpp"
#include "bake/set/run_capture.hpp"

namespace np::bake {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const char* state_name(ClipRunState s) {
  switch (s) {
    case ClipRunState::kRunning: return "running";
    case ClipRunState::kFailed: return "failed";
    case ClipRunState::kInterrupted: return "interrupted";
  }
  return "running";
}

std::string env_or_empty(const char* name) {
  const char* v = std::getenv(name);
  return v != nullptr ? v : "";
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  std::array<char, 32> buf{};
  std::strftime(buf.data(), buf.size(), "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf.data();
}

void write_json_file(const fs::path& path, const json& j) {
  write_text_file(path, j.dump(1) + "\n", "the bake's state");
}

/// Whether `squeue` still lists the Slurm task `job` ("JOBID_TASK"); true when it cannot tell.
bool slurm_task_listed(const std::string& job) {
  std::string text;
  const int rc = run_capture({"squeue", "-h", "-j", job, "-o", "%T"}, text, true);
  if (rc == -1 || rc == 127) return true;  // no squeue here
  // squeue fails on a job id it has forgotten, and lists nothing for one that has ended.
  return rc == 0 && !text.empty();
}

/// The fields of a clip record; throws json::exception on a field of the wrong type.
void read_clip_fields(const json& j, ClipRunRecord& r) {
  const std::string s = j.value("state", "");
  r.state = s == "failed"        ? ClipRunState::kFailed
            : s == "interrupted" ? ClipRunState::kInterrupted
                                 : ClipRunState::kRunning;
  r.host = j.value("host", "");
  r.pid = j.value("pid", 0LL);
  r.slurm_job = j.value("slurm_job", "");
  r.started_utc = j.value("started_utc", "");
  r.error = j.value("error", "");
  r.exit_code = j.value("exit_code", 0);
}

}  // namespace

std::optional<json> read_json_object(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  try {
    json j = json::parse(in);
    if (j.is_object()) return j;
  } catch (const json::exception&) {
  }
  return std::nullopt;
}

std::string host_name() {
  std::array<char, 256> buf{};
  if (gethostname(buf.data(), buf.size() - 1) != 0) return "";
  return buf.data();
}

ClipRunRecord this_process_record(ClipRunState state) {
  ClipRunRecord r;
  r.state = state;
  r.host = host_name();
  r.pid = static_cast<long long>(getpid());
  const std::string job = env_or_empty("SLURM_ARRAY_JOB_ID");
  const std::string task = env_or_empty("SLURM_ARRAY_TASK_ID");
  if (!job.empty() && !task.empty()) r.slurm_job = job + "_" + task;
  r.started_utc = utc_now();
  return r;
}

void write_clip_record(const fs::path& clip_dir, const ClipRunRecord& r) {
  json j{{"state", state_name(r.state)}, {"host", r.host}, {"pid", r.pid}, {"started_utc", r.started_utc}};
  if (!r.slurm_job.empty()) j["slurm_job"] = r.slurm_job;
  if (r.state == ClipRunState::kFailed) {
    j["error"] = r.error;
    j["exit_code"] = r.exit_code;
  }
  write_json_file(clip_dir / kClipStateFile, j);
}

std::optional<ClipRunRecord> read_clip_record(const fs::path& clip_dir) {
  const std::optional<json> j = read_json_object(clip_dir / kClipStateFile);
  if (!j) return std::nullopt;
  ClipRunRecord r;
  try {  // a record with a field of the wrong type is as good as none
    read_clip_fields(*j, r);
  } catch (const json::exception&) {
    return std::nullopt;
  }
  return r;
}

void clear_clip_record(const fs::path& clip_dir) {
  std::error_code ec;
  fs::remove(clip_dir / kClipStateFile, ec);
}

bool record_alive(const ClipRunRecord& r) {
  if (r.state != ClipRunState::kRunning) return false;
  if (!r.host.empty() && r.host == host_name() && r.pid > 0)
    return ::kill(static_cast<pid_t>(r.pid), 0) == 0 || errno != ESRCH;
  // Another machine's process cannot be looked at; Slurm knows whether its task still runs.
  return r.slurm_job.empty() || slurm_task_listed(r.slurm_job);
}

void write_set_record(const fs::path& out, const SetRunRecord& r) {
  json j{{"set_file", r.set_file}};
  if (!r.array_job.empty()) j["slurm_array_job"] = r.array_job;
  if (!r.manifest_job.empty()) j["slurm_manifest_job"] = r.manifest_job;
  write_json_file(out / kSetRunFile, j);
}

std::optional<SetRunRecord> read_set_record(const fs::path& out) {
  const std::optional<json> j = read_json_object(out / kSetRunFile);
  if (!j) return std::nullopt;
  SetRunRecord r;
  try {
    r.set_file = j->value("set_file", "");
    r.array_job = j->value("slurm_array_job", "");
    r.manifest_job = j->value("slurm_manifest_job", "");
  } catch (const json::exception&) {
    return std::nullopt;
  }
  return r;
}

}  // namespace np::bake
