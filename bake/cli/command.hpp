#pragma once
/// \file command.hpp
/// How `bake`'s subcommands plug into main: each `cmd_*.cpp` adds one CLI11 subcommand with its
/// options and registers the function that runs it. main parses, then runs the one chosen.

#include <CLI/CLI.hpp>

#include <functional>
#include <map>
#include <string>

#include "atlas/progress.hpp"

namespace np::bake {

/// Options every subcommand shares (`--quiet`, `--progress`).
struct CommonOptions {
  bool quiet = false;              ///< no progress, no summary; errors still go to stderr
  std::string progress = "auto";   ///< auto | bar | json | none
  /// The progress mode these options ask for (quiet wins).
  ProgressMode progress_mode() const;
};

/// Runs a parsed subcommand; returns the process exit code (see atlas/exit_codes.hpp).
/// May throw np::UserError, which main turns into one line on stderr and its exit code.
using CommandFn = std::function<int()>;

/// Subcommands by their CLI11 app, filled by the add_* functions.
using CommandTable = std::map<const CLI::App*, CommandFn>;

/// Adds `--quiet` and `--progress` to a subcommand.
void add_common_options(CLI::App& sub, CommonOptions& common);

void add_simulate_command(CLI::App& app, CommonOptions& common, CommandTable& table);
void add_validate_command(CLI::App& app, CommonOptions& common, CommandTable& table);
void add_render_command(CLI::App& app, CommonOptions& common, CommandTable& table);
void add_info_command(CLI::App& app, CommonOptions& common, CommandTable& table);
void add_run_command(CLI::App& app, CommonOptions& common, CommandTable& table);
void add_set_command(CLI::App& app, CommonOptions& common, CommandTable& table);

}  // namespace np::bake
