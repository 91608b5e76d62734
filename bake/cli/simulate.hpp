#pragma once
/// \file simulate.hpp
/// `bake simulate SCENE.yaml -o clip.h5 [--resume] [--threads N]` as a function, so `bake run`
/// can call it. It loads and validates the scene, steps the simulation, streams frames to a
/// hidden staging file next to `out` (checkpointed every `output.checkpoint_every_s` of simulated
/// time), and renames it to `out` only when complete, then writes the XDMF sidecar
/// (`out` with extension .xmf).
///
/// Exit codes (returned, or thrown as np::UserError): 0 done; 1 the simulation blew up (message
/// names the likely cause and a stable dt; no output left); 2 bad scene, or `--resume` of a
/// partial clip baked from a different scene; 3 output not writable; 130 interrupted by
/// SIGINT/SIGTERM (a checkpoint was written; `--resume` continues it bit-identically).

#include <string>

#include "bake/cli/command.hpp"

namespace np::bake {

struct SimulateArgs {
  std::string scene;    ///< the scene YAML file
  std::string out;      ///< the clip to write (clip.h5); its .xmf sidecar goes next to it
  bool resume = false;  ///< continue the partial clip a killed bake left next to `out`
  int threads = 0;      ///< worker threads; 0 = all hardware threads. Output is identical for any value.
};

/// Runs the whole bake; returns the process exit code (or throws np::UserError).
int run_simulate(const SimulateArgs& args, const CommonOptions& common);

/// The staging path a bake of `out` writes to (and `--resume` continues): `<dir>/.<name>.partial`.
std::string simulate_staging_path(const std::string& out);

}  // namespace np::bake
