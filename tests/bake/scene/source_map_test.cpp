#include <catch2/catch.hpp>

#include "bake/scene/source_map.hpp"

TEST_CASE("source map records keys and list entries and falls back to the closest parent") {
  const YAML::Node root = YAML::Load(
      "noodles:\n"
      "  count: 5\n"
      "tools:\n"
      "  - path:\n"
      "      keyframes: [[0, 0, 0], [1, 0.1, 0]]\n");
  const np::bake::SourceMap m = np::bake::SourceMap::of(root);
  REQUIRE(m.at("noodles.count").line == 2);
  REQUIRE(m.at("noodles.count").column == 10);
  REQUIRE(m.at("tools[0].path.keyframes[1]").line == 5);
  REQUIRE(m.at("tools[0].path.keyframes[1]").column == 30);
  REQUIRE(m.has("noodles.count"));
  REQUIRE_FALSE(m.has("noodles.mass_kg"));
  // Absent key: the position of its parent mapping's value.
  REQUIRE(m.at("noodles.mass_kg").line == 2);
  REQUIRE(m.at("solver.dt_s").line == 0);
}
