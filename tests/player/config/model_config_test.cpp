#include <catch2/catch.hpp>

#include <string>

#include "player/config/model_config.hpp"
#include "tests/support/temp_dir.hpp"

using namespace np;

namespace {

std::optional<food::ModelConfig> parse(const std::string& text, Diagnostics& diag) {
  return config::load_model_config_string(text, "kiosk.yaml", diag);
}

std::string all(const Diagnostics& diag) {
  std::string s;
  for (const auto& d : diag.items()) s += format(d) + "\n";
  return s;
}

}  // namespace

TEST_CASE("model config: an absent section gives the documented defaults", "[config]") {
  Diagnostics diag;
  const auto cfg = parse("display: {fps: 60}\n", diag);
  REQUIRE(diag.empty());
  REQUIRE(cfg);
  REQUIRE(cfg->pan.radius_m == 0.1625);
  REQUIRE(cfg->pan.grid_points_across == 21);
  REQUIRE(food::compile_model(*cfg).cell_count() == 317);
}

TEST_CASE("model config: every section is read", "[config]") {
  Diagnostics diag;
  const auto cfg = parse(R"(model:
  surface: half_ellipsoid
  seed: 7
  pan: {radius_m: 0.14, wall_height_m: 0.05, grid_points_across: 33, wall_band_m: 0.01}
  food: {mass_kg: 0.3, volume_m3: 5.0e-4, shape: flat}
  cylinder: {t1_m: 0.05, t2_per_m2: 100, mu_n: 0.1}
  ellipsoid: {t1p: 2.0, upsilon_m: 0.03}
  spill: {angle_of_repose_deg: 40, existence_particles: 100}
  collapse: {tolerance: 0.05, sweeps_per_step: 3, while_worked: false}
  texture: {lambda: 0.9}
  spatula: {width_m: 0.1}
  clock: {rest_rate: 0.5, worked_rate: 2.0, transition_probability: 1}
)",
                         diag);
  INFO(all(diag));
  REQUIRE(diag.empty());
  REQUIRE(cfg);
  REQUIRE(cfg->surface == food::SurfaceVariant::kHalfEllipsoid);
  REQUIRE(cfg->seed == 7);
  REQUIRE(cfg->pan.radius_m == 0.14);
  REQUIRE(cfg->pan.grid_points_across == 33);
  REQUIRE(cfg->food.shape == food::InitialShape::kFlat);
  REQUIRE(cfg->food.volume_m3 == 5.0e-4);
  REQUIRE(cfg->cylinder.t2_per_m2 == 100.0);
  REQUIRE(cfg->ellipsoid.t1p == 2.0);
  REQUIRE(cfg->spill.angle_of_repose_deg == 40.0);
  REQUIRE(cfg->spill.existence_particles == 100);
  REQUIRE(cfg->collapse.sweeps_per_step == 3);
  REQUIRE_FALSE(cfg->collapse.while_worked);
  REQUIRE(cfg->texture.lambda == 0.9);
  REQUIRE(cfg->spatula.width_m == 0.1);
  REQUIRE(cfg->clock.worked_rate == 2.0);
  REQUIRE(cfg->clock.transition_probability == 1.0);
}

TEST_CASE("model config: a typo'd key is rejected with line:column and a suggestion", "[config]") {
  Diagnostics diag;
  const auto cfg = parse("model:\n  cylinder:\n    t1_m: 0.05\n    nuu_m: 0.04\n", diag);
  REQUIRE_FALSE(cfg);
  REQUIRE(diag.size() == 1);
  const Diagnostic& d = diag.items()[0];
  REQUIRE(d.file == "kiosk.yaml");
  REQUIRE(d.line == 4);
  REQUIRE(d.column == 5);
  REQUIRE(d.key == "model.cylinder.nuu_m");
  REQUIRE(format(d).find("nu_m") != std::string::npos);  // did you mean
}

TEST_CASE("model config: out-of-range values name the key and the range", "[config]") {
  Diagnostics diag;
  const auto cfg = parse("model:\n  texture: {lambda: 1.5}\n  pan: {grid_points_across: 2}\n  spill: {angle_of_repose_deg: -3}\n", diag);
  REQUIRE_FALSE(cfg);
  REQUIRE(diag.size() == 3);
  const std::string text = all(diag);
  REQUIRE(text.find("kiosk.yaml:2:") != std::string::npos);
  REQUIRE(text.find("model.texture.lambda") != std::string::npos);
  REQUIRE(text.find("model.pan.grid_points_across") != std::string::npos);
  REQUIRE(text.find("model.spill.angle_of_repose_deg") != std::string::npos);
}

TEST_CASE("model config: the grid stops at the finest a kiosk frame affords", "[config]") {
  Diagnostics ok;
  const auto fine = parse("model:\n  pan: {grid_points_across: 256}\n", ok);
  REQUIRE(fine);
  CHECK(fine->pan.grid_points_across == 256);
  Diagnostics diag;
  CHECK_FALSE(parse("model:\n  pan: {grid_points_across: 257}\n", diag));
  REQUIRE(diag.size() == 1);
  CHECK(all(diag).rfind("kiosk.yaml:2:29:", 0) == 0);
  CHECK(all(diag).find("256") != std::string::npos);
}

TEST_CASE("model config: cross-field checks and bad choices", "[config]") {
  Diagnostics diag;
  const auto cfg = parse(
      "model:\n  surface: cube\n  clock: {rest_rate: 2, worked_rate: 1}\n  food: {mound_radius_m: 0.5}\n  pan: {wall_band_m: 0.2}\n",
      diag);
  REQUIRE_FALSE(cfg);
  const std::string text = all(diag);
  INFO(text);
  REQUIRE(diag.size() == 4);
  REQUIRE(text.find("model.surface") != std::string::npos);
  REQUIRE(text.find("model.clock.worked_rate") != std::string::npos);
  REQUIRE(text.find("model.food.mound_radius_m") != std::string::npos);
  REQUIRE(text.find("model.pan.wall_band_m") != std::string::npos);
}

TEST_CASE("model config: the shipped kiosk.yaml's model section loads", "[config]") {
  const std::string path = std::string(NP_SOURCE_DIR) + "/configs/kiosk.yaml";
  Diagnostics diag;
  const auto cfg = config::load_model_config(path, diag);
  INFO(all(diag));
  REQUIRE(cfg);
  REQUIRE(food::compile_model(*cfg).cell_count() == 317);
}

TEST_CASE("model config: kiosk.yaml's model section spells out exactly the defaults", "[config]") {
  Diagnostics diag;
  const auto cfg = config::load_model_config(std::string(NP_SOURCE_DIR) + "/configs/kiosk.yaml", diag);
  REQUIRE(cfg);
  const food::Model a = food::compile_model(*cfg), b = food::compile_model(food::ModelConfig{});
  food::State sa = food::initial_state(a), sb = food::initial_state(b);
  food::Scratch ca = food::make_scratch(a), cb = food::make_scratch(b);
  food::Stats st;
  food::PanMotion motion;
  motion.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()));
  food::SpatulaInput sp;
  for (int k = 0; k < 200; ++k) {
    sp.active = k > 100;
    sp.position_m = Eigen::Vector3d(0.0, -0.1 + 0.001 * k, 0.0);
    food::step(a, sa, ca, st, motion, sp);
    food::step(b, sb, cb, st, motion, sp);
  }
  REQUIRE(food::state_hash(sa) == food::state_hash(sb));
}
