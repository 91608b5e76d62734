// bake: noodlepan's offline toolchain (scene.yaml -> clip.h5 -> atlas/).
#include <exception>
#include <iostream>

#include "atlas/diagnostics.hpp"
#include "atlas/exit_codes.hpp"
#include "atlas/interrupt.hpp"
#include "bake/cli/command.hpp"

namespace np::bake {

ProgressMode CommonOptions::progress_mode() const {
  ProgressMode m = ProgressMode::kAuto;
  parse_progress_mode(progress, m);  // validated by CLI11's check below
  return resolve_progress_mode(m, quiet);
}

void add_common_options(CLI::App& sub, CommonOptions& common) {
  sub.add_flag("-q,--quiet", common.quiet, "Print nothing but errors");
  sub.add_option("--progress", common.progress,
                 "Progress output: auto (a bar on a terminal, JSON lines otherwise), bar, json or none")
      ->check(CLI::IsMember({"auto", "bar", "json", "none"}))
      ->capture_default_str();
}

}  // namespace np::bake

int main(int argc, char** argv) {
  using namespace np::bake;
  CLI::App app{
      "bake: turns a YAML noodle scene into a simulated clip (HDF5) and a looping texture atlas.\n"
      "Exit codes: 0 ok, 1 runtime failure, 2 bad input, 3 I/O failure, 130 interrupted.",
      "bake"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "bake 0.1.0 (clip format 1, atlas format 1)");

  CommonOptions common;
  CommandTable table;
  add_run_command(app, common, table);
  add_simulate_command(app, common, table);
  add_render_command(app, common, table);
  add_validate_command(app, common, table);
  add_info_command(app, common, table);
  add_set_command(app, common, table);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help / --version
    // Argument errors are bad input, reported as one line like every other user error.
    std::string what = e.what();
    for (char& c : what) {
      if (c == '\n') c = ' ';
    }
    std::cerr << "bake: error: " << what << " (fix: run 'bake --help' or 'bake SUBCOMMAND --help')\n";
    return np::to_int(np::ExitCode::kBadInput);
  }

  np::install_interrupt_handlers();
  try {
    for (const CLI::App* sub : app.get_subcommands()) {
      const auto it = table.find(sub);
      if (it != table.end()) return it->second();
    }
    std::cerr << "bake: error: no subcommand given (fix: run 'bake --help')\n";
    return np::to_int(np::ExitCode::kBadInput);
  } catch (const np::UserError& e) {
    std::cerr << "bake: " << e.what() << '\n';
    return np::to_int(e.code());
  } catch (const std::bad_alloc&) {
    std::cerr << "bake: error: out of memory (fix: use a smaller scene or more memory)\n";
    return np::to_int(np::ExitCode::kRuntime);
  } catch (const std::exception& e) {
    std::cerr << "bake: error: " << e.what() << '\n';
    return np::to_int(np::ExitCode::kRuntime);
  }
}
