// `bake set SET.yaml -o OUTDIR [--jobs N] [--threads N]` (bake/set/set_bake.hpp).
#include <iostream>
#include <memory>

#include "atlas/exit_codes.hpp"
#include "bake/cli/command.hpp"
#include "bake/cli/simulate.hpp"
#include "bake/set/set_bake.hpp"

namespace np::bake {

void add_set_command(CLI::App& app, CommonOptions& common, CommandTable& table) {
  auto opts = std::make_shared<SetBakeOptions>();
  CLI::App* sub = app.add_subcommand(
      "set",
      "Bake a clip set (docs/set-format.md): every clip not already complete is simulated and rendered to "
      "OUTDIR/<clip>/, several at once, then the cross-clip transitions go into OUTDIR/set.json. "
      "A rerun after an interruption bakes only what is missing.");
  sub->add_option("set", opts->set_file, "The set file (YAML)")->required();
  sub->add_option("-o,--out", opts->out, "Output directory (created if missing)")->required();
  sub->add_option("--jobs", opts->jobs,
                  "Clips baked at once (0 = half the cores, at least 1); output is identical for any value")
      ->check(CLI::Range(0, 256))
      ->capture_default_str();
  sub->add_option("--threads", opts->threads,
                  "Worker threads in all, shared by the clips baking at once (0 = all cores)")
      ->check(CLI::Range(0, 256))
      ->capture_default_str();
  add_common_options(*sub, common);
  table[sub] = [opts, &common] {
    opts->progress = common.progress_mode();
    opts->quiet = common.quiet;
    // Each clip's simulation runs silently: the set reports one line per clip state instead.
    const SimulateFn simulate = [](const std::string& scene, const std::string& out, bool resume, int threads) {
      CommonOptions silent;
      silent.quiet = true;
      silent.progress = "none";
      return run_simulate(SimulateArgs{scene, out, resume, threads}, silent);
    };
    return bake_set(*opts, simulate, std::cout);
  };
}

}  // namespace np::bake
