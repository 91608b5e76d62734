#pragma once
/// \file set_bake.hpp
/// `bake set SET.yaml -o OUTDIR`: bakes every clip of a set that is not already complete,
/// several at once, then finds the cross-clip transitions and writes OUTDIR/set.json
/// (atlas/set_manifest.hpp). Layout: OUTDIR/<clip>/clip.h5 (+ .xmf), OUTDIR/<clip>/atlas/,
/// OUTDIR/<clip>/render.json (the render options the atlas was made with), OUTDIR/set.json.
///
/// A clip is complete when its clip.h5 is complete and holds the current scene text, its
/// atlas.json names that clip.h5's SHA-256, and render.json matches the clip's render options;
/// a complete clip is not baked again. An incomplete clip resumes a partial clip.h5 of the same
/// scene (`bake simulate --resume`), or simulates afresh, then renders; a clip whose simulation
/// is complete but whose atlas is missing or stale is only rendered.
///
/// The output does not depend on `jobs` or `threads`: every clip is baked by the deterministic
/// simulator and renderer alone, and the transition search splits work by fixed clip pairs.

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <string>

#include "atlas/progress.hpp"
#include "bake/set/set_file.hpp"

namespace np::bake {

/// Simulates `scene` into the clip file `out` with `threads` workers, continuing a partial bake
/// of the same scene when `resume`; returns an exit code (0, or 130 when interrupted with a
/// checkpoint written) or throws np::UserError. `bake set` passes `bake simulate`'s code.
using SimulateFn = std::function<int(const std::string& scene, const std::string& out, bool resume, int threads)>;

struct SetBakeOptions {
  std::string set_file;  ///< the set YAML
  std::string out;       ///< OUTDIR
  int jobs = 0;          ///< clips baked at once; 0 = max(1, cores / 2)
  int threads = 0;       ///< worker threads in all; 0 = all cores. Each clip gets threads / jobs.
  ProgressMode progress = ProgressMode::kNone;  ///< bar: a line per clip state on stderr; json: events on stdout
  bool quiet = false;                           ///< no summary
  std::string only_clip;                        ///< bake this clip alone and write no set.json (a Slurm task)
  bool manifest_only = false;                   ///< bake nothing: set.json once every clip is complete, else exit 1
};

/// Loads and checks the set file; every problem but the last goes to stderr, the last is thrown
/// (np::UserError, exit 2).
LoadedSet load_set_or_throw(const std::string& file);
/// Creates OUTDIR if needed (exit 3 naming it when it cannot be) and, with `record`, records the
/// set file in OUTDIR/bake-set.json; returns OUTDIR made absolute.
std::filesystem::path prepare_set_out_dir(const std::string& out, const std::string& set_file, bool record);

/// Runs the whole set bake; returns the exit code (0, or 130 interrupted: every clip keeps its
/// checkpoint or finished files and no set.json is written) or throws np::UserError.
int bake_set(const SetBakeOptions& options, const SimulateFn& simulate, std::ostream& summary);

}  // namespace np::bake
