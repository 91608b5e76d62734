#pragma once
/// \file exit_codes.hpp
/// The process exit codes both CLIs use (DESIGN.md, "CLI contract").

namespace np {

/// Exit status of `bake` and `player`. Scripts and build servers branch on these values,
/// so they are part of the CLI contract: never renumber one.
enum class ExitCode : int {
  kOk = 0,            ///< success
  kRuntime = 1,       ///< runtime failure, e.g. the simulation blew up
  kBadInput = 2,      ///< bad input: scene, file or arguments
  kIo = 3,            ///< I/O failure: disk full, unwritable path
  kInterrupted = 130  ///< interrupted by SIGINT/SIGTERM (a checkpoint was written where possible)
};

/// The integer a `main` returns for `code`.
constexpr int to_int(ExitCode code) { return static_cast<int>(code); }

}  // namespace np
