#pragma once
/// \file set_status.hpp
/// `bake set --status OUTDIR`: for a local bake and a Slurm run alike, which clips of the set
/// are complete, running, failed (with the failed bake's one-line error and its log), stopped
/// short (interrupted, or a task that ended without a word) or missing, and whether set.json is
/// there. Reads files only: it never opens a clip another bake may be writing.

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "atlas/progress.hpp"
#include "bake/set/set_file.hpp"

namespace np::bake {

enum class ClipStatusKind { kComplete, kRunning, kFailed, kInterrupted, kMissing };

struct ClipStatus {
  std::string name;
  ClipStatusKind kind = ClipStatusKind::kMissing;
  std::string detail;  ///< the error, where it runs, or why it is missing
  std::string log;     ///< OUTDIR/logs/<clip>.log when there is one (a Slurm task's output)
};

struct SetStatus {
  std::string set_file;
  std::vector<ClipStatus> clips;
  bool manifest = false;  ///< OUTDIR/set.json is there
  std::string array_job;  ///< the last Slurm submission, if any
  std::string manifest_job;
};

/// The status of every clip of `ls` baked into `out`.
SetStatus set_status(const LoadedSet& ls, const std::filesystem::path& out);
/// "complete", "running", "failed", "interrupted" or "missing".
const char* status_name(ClipStatusKind k);
/// One line per clip and a summary line (bar/none), or one JSON object per clip and a summary
/// object (json).
void print_status(const SetStatus& s, ProgressMode mode, std::ostream& os);
/// `bake set --status`: the set file is `set_file`, or (when empty) the one OUTDIR/bake-set.json
/// names. Returns the exit code: 0 (whatever the clips' states), or throws np::UserError.
int run_set_status(const std::string& set_file, const std::string& out, ProgressMode mode, std::ostream& os);

}  // namespace np::bake
