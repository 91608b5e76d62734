#pragma once
/// \file set_state.hpp
/// What a bake of a set leaves behind for `bake set --status`, beside the clips themselves:
///   OUTDIR/<clip>/bake-state.json  while a clip is being baked (running) or after its bake
///                                  stopped short (failed, with the one-line error; interrupted),
///                                  removed once the clip is complete;
///   OUTDIR/bake-set.json           the set file the directory is baked from and the last Slurm
///                                  submission's job ids.
/// Neither is part of the set's output: a complete set is the same bytes with or without them.

#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

namespace np::bake {

enum class ClipRunState { kRunning, kFailed, kInterrupted };

/// One clip's bake, as recorded by the process that ran it.
struct ClipRunRecord {
  ClipRunState state = ClipRunState::kRunning;
  std::string host;       ///< gethostname() of the baking process
  long long pid = 0;      ///< its process id on that host
  std::string slurm_job;  ///< "JOBID_TASK" under Slurm, else ""
  std::string started_utc;
  std::string error;  ///< the one-line error of a failed bake
  int exit_code = 0;  ///< the failed bake's exit code
};

/// OUTDIR/bake-set.json.
struct SetRunRecord {
  std::string set_file;      ///< absolute path of the set file
  std::string array_job;     ///< the last Slurm submission's array job id ("" if none)
  std::string manifest_job;  ///< and its dependent manifest job id
};

inline constexpr const char* kClipStateFile = "bake-state.json";
inline constexpr const char* kSetRunFile = "bake-set.json";

/// A record for this process, now, in `state` (host, pid, SLURM_ARRAY_JOB_ID/TASK_ID).
ClipRunRecord this_process_record(ClipRunState state);
/// Writes `r` to `clip_dir`/bake-state.json (atomically; throws UserError exit 3 on failure).
void write_clip_record(const std::filesystem::path& clip_dir, const ClipRunRecord& r);
/// The record in `clip_dir`, or nullopt when there is none (or it is unreadable).
std::optional<ClipRunRecord> read_clip_record(const std::filesystem::path& clip_dir);
/// Removes `clip_dir`/bake-state.json.
void clear_clip_record(const std::filesystem::path& clip_dir);
/// True unless a running record's process is known to be gone: same host and no such pid, or
/// a Slurm task that `squeue` no longer lists.
bool record_alive(const ClipRunRecord& r);

void write_set_record(const std::filesystem::path& out, const SetRunRecord& r);
std::optional<SetRunRecord> read_set_record(const std::filesystem::path& out);

/// The JSON object in `path`, or nullopt when it is missing, unreadable or not an object: the
/// bake's own small files (records, render stamps), which a damaged copy must not stop.
std::optional<nlohmann::json> read_json_object(const std::filesystem::path& path);

/// Name of this machine (gethostname), "" if unknown.
std::string host_name();

}  // namespace np::bake
