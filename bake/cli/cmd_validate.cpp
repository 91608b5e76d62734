// `bake validate SCENE.yaml`: loads and checks a scene without simulating it. Every problem is
// printed as one line (file:line:column: error: key: message (fix: ...)); exit 2 if any.
#include <iostream>
#include <memory>

#include "atlas/diagnostics.hpp"
#include "bake/cli/command.hpp"
#include "bake/scene/scene.hpp"

namespace np::bake {
namespace {

int run_validate(const std::string& path, const CommonOptions& common) {
  Diagnostics diag;
  const std::optional<Scene> scene = load_scene(path, diag);
  if (!scene) {
    for (std::size_t i = 0; i + 1 < diag.items().size(); ++i) std::cerr << "bake: " << format(diag.items()[i]) << '\n';
    throw UserError(ExitCode::kBadInput, diag.items().back());
  }
  if (!common.quiet) {
    const sim::ModelSpec& m = scene->model;
    std::cout << path << ": ok: scene '" << m.name << "', " << m.noodles.count << " noodles x "
              << m.noodles.masses_per_noodle << " masses (" << m.noodles.count * m.noodles.masses_per_noodle
              << " masses), " << m.tools.size() << " tools, " << scene->frame_count() << " frames at " << m.fps
              << " fps, " << integrator_name(m.solver.integrator) << " dt " << m.solver.dt_s << " s x "
              << m.solver.substeps << " substeps, contact " << contact_model_name(m.contact.model) << "/"
              << broadphase_name(m.contact.broadphase) << '\n';
  }
  return to_int(ExitCode::kOk);
}

}  // namespace

void add_validate_command(CLI::App& app, CommonOptions& common, CommandTable& table) {
  auto path = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand(
      "validate", "Check a scene file without simulating it: every error with file:line:column and the key");
  sub->add_option("scene", *path, "Scene file (YAML, see docs/scene.md)")->required();
  add_common_options(*sub, common);
  table[sub] = [path, &common] { return run_validate(*path, common); };
}

}  // namespace np::bake
