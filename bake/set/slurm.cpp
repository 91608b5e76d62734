// `bake set --slurm` (bake/set/slurm.hpp): the batch scripts, and submitting them with sbatch.
#include "bake/set/slurm.hpp"

#include <iostream>
#include <sstream>

#include "atlas/diagnostics.hpp"
#include "atlas/set_manifest.hpp"
#include "atlas/staged_path.hpp"
#include "bake/set/run_capture.hpp"
#include "bake/set/set_bake.hpp"
#include "bake/set/set_state.hpp"
#include "bake/set/set_status.hpp"

namespace np::bake {
namespace {

namespace fs = std::filesystem;

/// "0-3,5,7-8": Slurm's array syntax for sorted indices, short even for thousands of tasks.
std::string array_spec(const std::vector<std::size_t>& tasks) {
  std::string s;
  for (std::size_t k = 0; k < tasks.size();) {
    std::size_t e = k;
    while (e + 1 < tasks.size() && tasks[e + 1] == tasks[e] + 1) ++e;
    s += (s.empty() ? "" : ",") + std::to_string(tasks[k]) + (e > k ? "-" + std::to_string(tasks[e]) : "");
    k = e + 1;
  }
  return s;
}

/// The #SBATCH lines both scripts share.
std::string common_directives(const SlurmOptions& o) {
  std::string s = "#SBATCH --cpus-per-task=" + std::to_string(o.cpus_per_task) + "\n";
  if (!o.partition.empty()) s += "#SBATCH --partition=" + o.partition + "\n";
  if (!o.time.empty()) s += "#SBATCH --time=" + o.time + "\n";
  return s;
}

/// `bake set SET -o OUT` quoted, for the scripts' command lines.
std::string bake_set_command(const std::string& bake_exe, const fs::path& set_file, const fs::path& out) {
  return shell_quote(bake_exe) + " set " + shell_quote(set_file.string()) + " -o " + shell_quote(out.string());
}

std::string clips_script(const LoadedSet& ls, const std::vector<std::size_t>& tasks, const std::string& cmd,
                         const fs::path& out, const SlurmOptions& o) {
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# Written by bake set --slurm: array task i bakes clip i of " << ls.set.file << " (set order).\n"
    << "#SBATCH --job-name=" << shell_quote("bake-set-" + ls.set.name) << "\n"
    << "#SBATCH --array=" << array_spec(tasks) << "\n"
    << common_directives(o) << "#SBATCH --output=" << shell_quote((out / "logs" / "slurm-%A_%a.out").string()) << "\n"
    << "set -eu\n"
    << "clips=(";
  for (std::size_t i = 0; i < ls.set.clips.size(); ++i) s << (i == 0 ? "" : " ") << ls.set.clips[i].name;
  s << ")\n"
    << "clip=${clips[$SLURM_ARRAY_TASK_ID]}\n"
    << "exec >" << shell_quote((out / "logs").string() + "/") << "\"$clip.log\" 2>&1\n"
    << "exec " << cmd << " --clip \"$clip\" --threads \"${SLURM_CPUS_PER_TASK:-1}\" --progress bar\n";
  return s.str();
}

std::string manifest_script(const LoadedSet& ls, const std::string& cmd, const fs::path& out, const SlurmOptions& o) {
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# Written by bake set --slurm: once the clips' array has ended, set.json, or a clear failure\n"
    << "# naming the clips that are not complete.\n"
    << "#SBATCH --job-name=" << shell_quote("bake-set-" + ls.set.name + "-manifest") << "\n"
    << common_directives(o) << "#SBATCH --output=" << shell_quote((out / "logs" / "manifest.log").string()) << "\n"
    << "exec " << cmd << " --manifest-only --threads \"${SLURM_CPUS_PER_TASK:-1}\" --progress none\n";
  return s.str();
}

/// sbatch --parsable ARGS SCRIPT; returns the job id or throws (exit 1) saying why.
std::string sbatch(std::vector<std::string> args, const fs::path& script) {
  args.insert(args.begin(), {"sbatch", "--parsable"});
  args.push_back(script.string());
  std::string text;
  const int rc = run_capture(args, text);
  if (rc == 127)
    throw UserError(ExitCode::kRuntime,
                    "error: sbatch is not on PATH (fix: run on a host that submits Slurm jobs, or add --dry-run to "
                    "see the scripts)");
  const std::string id = text.substr(0, text.find_first_of(";\n"));
  if (rc != 0 || id.empty() || id.find_first_not_of("0123456789") != std::string::npos)
    throw UserError(ExitCode::kRuntime, "error: " + script.string() + ": sbatch refused it (exit " +
                                            std::to_string(rc) +
                                            "; its message is above) (fix: check --partition and --time with sinfo)");
  return id;
}

void write_script(const fs::path& path, const std::string& text) { write_text_file(path, text, "the batch script"); }

/// The clips to submit (neither complete nor running); notes the running ones on `os`.
std::vector<std::size_t> clips_to_submit(const SetStatus& st, bool quiet, std::ostream& os) {
  std::vector<std::size_t> tasks;
  for (std::size_t i = 0; i < st.clips.size(); ++i) {
    const ClipStatus& c = st.clips[i];
    if (c.kind == ClipStatusKind::kRunning) {
      if (!quiet) os << "bake: " << c.name << " is running (" << c.detail << "); not submitted again\n";
    } else if (c.kind != ClipStatusKind::kComplete) {
      tasks.push_back(i);
    }
  }
  return tasks;
}

void require_plain_path(const fs::path& p, const std::string& what) {
  const std::string s = p.string();
  if (s.find_first_of("%\n") != std::string::npos)
    fail_input(s, "", what + " holds '%' or a newline, which Slurm's --output would rewrite",
               "bake into a directory whose path has neither");
}

void print_dry_run(const SlurmScripts& sc, const fs::path& out, std::ostream& os) {
  if (!sc.clips.empty()) os << "# " << (out / "slurm" / "clips.sbatch").string() << "\n" << sc.clips << "\n";
  os << "# " << (out / "slurm" / "manifest.sbatch").string() << "\n" << sc.manifest << "\n";
  if (!sc.clips.empty()) os << "sbatch --parsable " << shell_quote((out / "slurm" / "clips.sbatch").string()) << "\n";
  os << "sbatch --parsable" << (sc.clips.empty() ? "" : " --dependency=afterany:<the clips' job id>") << " "
     << shell_quote((out / "slurm" / "manifest.sbatch").string()) << "\n";
}

}  // namespace

std::string shell_quote(const std::string& value) {
  std::string q = "'";
  for (const char ch : value) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}

SlurmScripts slurm_scripts(const LoadedSet& ls, const std::vector<std::size_t>& tasks, const std::string& bake_exe,
                           const fs::path& set_file, const fs::path& out, const SlurmOptions& options) {
  const std::string cmd = bake_set_command(bake_exe, set_file, out);
  SlurmScripts s;
  if (!tasks.empty()) s.clips = clips_script(ls, tasks, cmd, out, options);
  s.manifest = manifest_script(ls, cmd, out, options);
  return s;
}

int submit_set(const std::string& set_file, const std::string& out, const SlurmOptions& options, bool quiet,
               std::ostream& os) {
  const LoadedSet ls = load_set_or_throw(set_file);
  const fs::path out_dir = fs::absolute(out).lexically_normal();
  const fs::path set_path = fs::absolute(set_file).lexically_normal();
  require_plain_path(out_dir, "the output directory");
  if (!options.dry_run) prepare_set_out_dir(out, set_file, true);
  const SetStatus st = set_status(ls, out_dir);
  const std::vector<std::size_t> tasks = clips_to_submit(st, quiet, os);
  if (tasks.empty() && st.manifest) {
    if (!quiet)
      os << "bake: nothing to submit: every clip of " << ls.set.file << " is complete and set.json is written\n";
    return to_int(ExitCode::kOk);
  }
  std::error_code ec;
  const std::string exe = fs::read_symlink("/proc/self/exe", ec).string();
  const SlurmScripts sc = slurm_scripts(ls, tasks, ec ? std::string("bake") : exe, set_path, out_dir, options);
  if (options.dry_run) {
    print_dry_run(sc, out_dir, os);
    return to_int(ExitCode::kOk);
  }
  fs::create_directories(out_dir / "slurm");
  fs::create_directories(out_dir / "logs");
  // A set.json must never describe atlases that are about to change, and an old failure's
  // record must not outlive the resubmission that replaces it.
  if (!tasks.empty()) fs::remove(out_dir / atlas::kSetManifestFile, ec);
  for (const std::size_t i : tasks) clear_clip_record(out_dir / ls.set.clips[i].name);
  SetRunRecord rec{set_path.string(), "", ""};
  if (!sc.clips.empty()) {
    write_script(out_dir / "slurm" / "clips.sbatch", sc.clips);
    rec.array_job = sbatch({}, out_dir / "slurm" / "clips.sbatch");
  }
  write_script(out_dir / "slurm" / "manifest.sbatch", sc.manifest);
  rec.manifest_job = sbatch(rec.array_job.empty() ? std::vector<std::string>{}
                                                  : std::vector<std::string>{"--dependency=afterany:" + rec.array_job},
                            out_dir / "slurm" / "manifest.sbatch");
  write_set_record(out_dir, rec);
  if (!quiet) {
    os << "bake: submitted " << tasks.size() << " of " << ls.set.clips.size() << " clips of " << ls.set.file
       << (rec.array_job.empty() ? std::string() : " as Slurm array job " + rec.array_job) << " and set.json as job "
       << rec.manifest_job << "; logs in " << (out_dir / "logs").string() << "; follow with: bake set --status " << out
       << "\n";
  } else {  // the ids alone, for a script that submits and then waits on them
    os << rec.array_job << (rec.array_job.empty() ? "" : " ") << rec.manifest_job << "\n";
  }
  return to_int(ExitCode::kOk);
}

}  // namespace np::bake
