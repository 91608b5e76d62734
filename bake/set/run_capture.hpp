#pragma once
/// \file run_capture.hpp
/// Running a helper program (sbatch, squeue) and reading what it prints: no shell, so no
/// argument is ever re-parsed.

#include <string>
#include <vector>

namespace np::bake {

/// Runs `argv` (argv[0] found on PATH) and waits for it. Its stdout goes to `out`; its stderr
/// passes through, or to /dev/null with `quiet_stderr`. Returns its exit code, 128 + the signal
/// that killed it, 127 when it cannot be found, or -1 when it cannot be started.
int run_capture(const std::vector<std::string>& argv, std::string& out, bool quiet_stderr = false);

}  // namespace np::bake
