// configs/serving.yaml, the cook's portion (issue 16): `bake validate` accepts it through the real
// binary, and the loaded scene is what the file promises (about 0.4 kg of 2 mm x 25 cm noodles
// with at least 24 masses each, in the thesis's pan, stirred by chopsticks). No bake: the scene
// takes minutes to simulate, so this checks the file, not the clip (docs/scene.md, "serving").
#include <catch2/catch.hpp>

#include <optional>
#include <regex>
#include <string>

#include "atlas/diagnostics.hpp"
#include "bake/scene/scene.hpp"
#include "tests/support/run_command.hpp"
#include "tests/support/temp_dir.hpp"

namespace {

std::string bake() { return (np::test::binary_dir() / "bake/cli/bake").string(); }
std::string serving() { return (np::test::source_dir() / "configs/serving.yaml").string(); }

}  // namespace

TEST_CASE("bake validate configs/serving.yaml exits 0 with one summary line") {
  const auto r = np::test::run_command({bake(), "validate", serving()});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  REQUIRE(r.err.empty());
  std::smatch m;
  const std::regex summary(R"(^.*serving\.yaml: ok: scene 'serving', (\d+) noodles x (\d+) masses .*, (\d+) tools?, (\d+) frames at 28 fps, .*\n$)");
  INFO(r.out);
  REQUIRE(std::regex_match(r.out, m, summary));
  REQUIRE(std::stoi(m[1]) >= 400);
  REQUIRE(std::stoi(m[1]) <= 500);
  REQUIRE(std::stoi(m[2]) >= 24);
  REQUIRE(std::stoi(m[3]) >= 1);
  REQUIRE(std::stoi(m[4]) >= 6 * 28);  // a loop of 6 s or more
}

TEST_CASE("configs/serving.yaml is a cook's portion in the thesis's pan") {
  np::Diagnostics diag;
  const std::optional<np::bake::Scene> s = np::bake::load_scene(serving(), diag);
  INFO((diag.items().empty() ? std::string() : np::format(diag.items().front())));
  REQUIRE(s.has_value());
  const np::sim::ModelSpec& m = s->model;
  REQUIRE(m.name == "serving");
  REQUIRE(m.pan.radius_m == 0.1625);
  REQUIRE(m.pan.wall_height_m == 0.064);
  const np::sim::NoodleSpec& n = m.noodles;
  REQUIRE(n.diameter_m == 0.002);
  REQUIRE(n.length_m == Approx(0.25).margin(0.03));
  REQUIRE(n.masses_per_noodle >= 24);
  REQUIRE(n.count * n.mass_kg == Approx(0.4).margin(0.05));  // the portion, kg
  // One strand's mass is that of a cooked-pasta cylinder (about 1050 kg/m^3), within 20 %.
  const double cylinder_kg = 1050.0 * 3.14159265358979 * 0.25 * n.diameter_m * n.diameter_m * n.length_m;
  REQUIRE(n.mass_kg == Approx(cylinder_kg).epsilon(0.2));
  REQUIRE(!m.tools.empty());
  REQUIRE(m.fps == 28.0);
}
