// Placeholder until the 'info' subcommand lands: it exists so the CLI builds; it does nothing.
#include <iostream>

#include "bake/cli/command.hpp"

namespace np::bake {

void add_info_command(CLI::App& app, CommonOptions& common, CommandTable& table) {
  CLI::App* sub = app.add_subcommand("info", "(not built yet)");
  add_common_options(*sub, common);
  table[sub] = [] {
    std::cerr << "bake: error: 'info' is not built yet\n";
    return 1;
  };
}

}  // namespace np::bake
