// `bake set SET.yaml -o OUTDIR [--jobs N] [--threads N]` (bake/set/set_bake.hpp), its Slurm
// submission (bake/set/slurm.hpp) and `--status OUTDIR` (bake/set/set_status.hpp).
#include <iostream>
#include <memory>

#include "atlas/diagnostics.hpp"
#include "atlas/exit_codes.hpp"
#include "bake/cli/command.hpp"
#include "bake/cli/simulate.hpp"
#include "bake/set/set_bake.hpp"
#include "bake/set/set_status.hpp"
#include "bake/set/slurm.hpp"

namespace np::bake {
namespace {

struct SetCommand {
  SetBakeOptions bake;
  SlurmOptions slurm;
  bool use_slurm = false;
  std::string status_dir;
};

void add_slurm_options(CLI::App& sub, SetCommand& cmd) {
  CLI::Option* slurm = sub.add_flag(
      "--slurm", cmd.use_slurm,
      "Submit the clips that are not complete as a Slurm job array (sbatch) and set.json as a job after it, "
      "instead of baking here; prints the job ids (docs/batch.md)");
  sub.add_option("--partition", cmd.slurm.partition, "Slurm partition (default: the cluster's)")->needs(slurm);
  sub.add_option("--time", cmd.slurm.time, "Slurm time limit per clip task, e.g. 30:00 (default: the partition's)")
      ->needs(slurm);
  sub.add_option("--cpus-per-task", cmd.slurm.cpus_per_task, "CPUs per clip task, its bake's threads")
      ->check(CLI::Range(1, 256))
      ->capture_default_str()
      ->needs(slurm);
  sub.add_flag("--dry-run", cmd.slurm.dry_run, "Print the batch scripts and sbatch lines; submit and write nothing")
      ->needs(slurm);
}

void add_task_options(CLI::App& sub, SetCommand& cmd) {
  sub.add_option("--status", cmd.status_dir,
                 "Say which clips of the set baked into this directory are complete, running, failed or missing "
                 "(local and Slurm bakes alike); the set file may be left out")
      ->type_name("OUTDIR");
  sub.add_option("--clip", cmd.bake.only_clip, "Bake this clip alone and write no set.json (what a Slurm task runs)")
      ->type_name("NAME");
  sub.add_flag("--manifest-only", cmd.bake.manifest_only,
               "Bake nothing: write set.json once every clip is complete, else fail naming the missing ones "
               "(what the final Slurm job runs)");
}

/// The mode's argument rules, beyond what CLI11 checks.
void check_mode(const SetCommand& cmd) {
  const auto need = [](bool ok, const std::string& what, const std::string& fix) {
    if (!ok) throw UserError(ExitCode::kBadInput, "error: bake set: " + what + " (fix: " + fix + ")");
  };
  if (!cmd.status_dir.empty()) {
    need(!cmd.use_slurm && cmd.bake.only_clip.empty() && !cmd.bake.manifest_only,
         "--status only reads; it takes no --slurm, --clip or --manifest-only", "run --status on its own");
    return;
  }
  need(!cmd.bake.set_file.empty(), "the set file is missing", "bake set SET.yaml -o OUTDIR");
  need(!cmd.bake.out.empty(), "--out is missing", "bake set SET.yaml -o OUTDIR");
  need(!(cmd.use_slurm && (!cmd.bake.only_clip.empty() || cmd.bake.manifest_only)),
       "--slurm submits every missing clip itself", "leave out --clip and --manifest-only");
  need(cmd.bake.only_clip.empty() || !cmd.bake.manifest_only, "--clip and --manifest-only exclude each other",
       "give one of them");
  // Both go into #SBATCH lines verbatim: a space or a newline there would write another line.
  const auto plain = [](const std::string& v) {
    return v.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-:.,") ==
           std::string::npos;
  };
  need(plain(cmd.slurm.partition) && plain(cmd.slurm.time),
       "--partition and --time take letters, digits and _ - : . , only", "e.g. --partition batch --time 30:00");
}

}  // namespace

void add_set_command(CLI::App& app, CommonOptions& common, CommandTable& table) {
  auto cmd = std::make_shared<SetCommand>();
  CLI::App* sub = app.add_subcommand(
      "set",
      "Bake a clip set or sweep (docs/set-format.md): every clip not already complete is simulated and rendered to "
      "OUTDIR/<clip>/, several at once, then the cross-clip transitions go into OUTDIR/set.json. "
      "A rerun after an interruption bakes only what is missing. --slurm runs the same work as Slurm jobs "
      "(docs/batch.md).");
  sub->add_option("set", cmd->bake.set_file, "The set file (YAML)");
  sub->add_option("-o,--out", cmd->bake.out, "Output directory (created if missing)");
  sub->add_option("--jobs", cmd->bake.jobs,
                  "Clips baked at once (0 = half the cores, at least 1); output is identical for any value")
      ->check(CLI::Range(0, 256))
      ->capture_default_str();
  sub->add_option("--threads", cmd->bake.threads,
                  "Worker threads in all, shared by the clips baking at once (0 = all cores)")
      ->check(CLI::Range(0, 256))
      ->capture_default_str();
  add_slurm_options(*sub, *cmd);
  add_task_options(*sub, *cmd);
  add_common_options(*sub, common);
  table[sub] = [cmd, &common] {
    check_mode(*cmd);
    if (!cmd->status_dir.empty())
      return run_set_status(cmd->bake.set_file, cmd->status_dir,
                            common.progress == "json" ? ProgressMode::kJson : ProgressMode::kBar, std::cout);
    if (cmd->use_slurm) return submit_set(cmd->bake.set_file, cmd->bake.out, cmd->slurm, common.quiet, std::cout);
    cmd->bake.progress = common.progress_mode();
    cmd->bake.quiet = common.quiet;
    // Each clip's simulation runs silently: the set reports one line per clip state instead.
    const SimulateFn simulate = [](const std::string& scene, const std::string& out, bool resume, int threads) {
      CommonOptions silent;
      silent.quiet = true;
      silent.progress = "none";
      return run_simulate(SimulateArgs{scene, out, resume, threads}, silent);
    };
    return bake_set(cmd->bake, simulate, std::cout);
  };
}

}  // namespace np::bake
