#pragma once
/// \file run_command.hpp
/// Runs a built CLI as a child process and captures its exit code and output, for end-to-end
/// tests of the CLI contract (exit codes, one-line errors).

#include <string>
#include <vector>

namespace np::test {

/// What a finished child process left behind.
struct CommandResult {
  int exit_code = -1;   ///< the exit status, or 128 + signal number if it was killed
  std::string out;      ///< everything it wrote to stdout
  std::string err;      ///< everything it wrote to stderr
  double wall_s = 0.0;  ///< from start to exit
  long peak_rss_kib = 0;  ///< its peak resident memory (getrusage's ru_maxrss)
};

/// Runs `argv[0]` with `argv` (no shell), stdin from /dev/null, and waits at most `timeout_s`
/// (killed with SIGKILL after that, exit_code 137). `env` entries ("K=V") are added to the
/// environment.
CommandResult run_command(const std::vector<std::string>& argv, double timeout_s = 120.0,
                          const std::vector<std::string>& env = {});

/// Starts `argv[0]` with `argv` in the background with file descriptor `silenced` (1 or 2) sent
/// to /dev/null, for tests that signal a running program; returns its pid (-1 on failure).
int spawn_silenced(const std::vector<std::string>& argv, int silenced);

/// Waits at most `timeout_s` until process `pid` catches `signal` (Linux: its SigCgt mask in
/// /proc), so a test signals a program that has started, not one still loading its libraries on
/// a busy machine. Returns whether it does.
bool wait_for_handler(int pid, int signal, double timeout_s);

/// How a signalled process ended.
struct Reaped {
  int exit_code = -1;  ///< its exit status, or 128 + signal number if the signal killed it
  double seconds = 0;  ///< from the signal to its exit
};

/// Sends `signal` to `pid` (a child of this process) and waits for it to exit.
Reaped signal_and_reap(int pid, int signal);

}  // namespace np::test
