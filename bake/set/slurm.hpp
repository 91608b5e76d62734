#pragma once
/// \file slurm.hpp
/// `bake set SET.yaml -o OUTDIR --slurm`: the set's clips that are neither complete nor running
/// become one Slurm job array (task i = clip i in set order, each `bake set --clip NAME` with the
/// allocation's CPUs as threads), and a job that depends on it (afterany) runs
/// `bake set --manifest-only`, which writes set.json or fails naming the clips that are missing.
/// A task runs the same code as a local bake, so the clips and set.json are the same bytes.
/// Files: OUTDIR/slurm/clips.sbatch and manifest.sbatch (the scripts), OUTDIR/logs/<clip>.log
/// (a task's output), OUTDIR/logs/manifest.log, and the job ids in OUTDIR/bake-set.json.

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "bake/set/set_file.hpp"

namespace np::bake {

struct SlurmOptions {
  std::string partition;  ///< --partition ("" = the cluster's default)
  std::string time;       ///< --time limit per task ("" = the partition's default)
  int cpus_per_task = 1;  ///< --cpus-per-task: one clip's simulation and render threads
  bool dry_run = false;   ///< print the scripts and the sbatch lines, submit and write nothing
};

/// The two batch scripts of one submission.
struct SlurmScripts {
  std::string clips;     ///< the job array; empty when no clip needs baking
  std::string manifest;  ///< the dependent set.json job
};

/// Builds the scripts for the clips `tasks` (indices into `ls.set.clips`). Pure: the same
/// arguments give the same text. `bake_exe`, `set_file` and `out` must be absolute.
SlurmScripts slurm_scripts(const LoadedSet& ls, const std::vector<std::size_t>& tasks, const std::string& bake_exe,
                           const std::filesystem::path& set_file, const std::filesystem::path& out,
                           const SlurmOptions& options);

/// `value` quoted for bash ('...' with ' escaped).
std::string shell_quote(const std::string& value);

/// Plans, writes the scripts and submits them with sbatch (or, with dry_run, prints them);
/// returns the exit code, or throws np::UserError (1 when sbatch is missing or fails).
int submit_set(const std::string& set_file, const std::string& out, const SlurmOptions& options, bool quiet,
               std::ostream& os);

}  // namespace np::bake
