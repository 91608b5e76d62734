#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "bake/render/transitions.hpp"
#include "tests/bake/render/clip_fixtures.hpp"

TEST_CASE("the cost of a frame with itself is 0 and the cost is symmetric", "[render][transitions]") {
  const auto clip = np::test::make_stirred_clip(12, 6, 60, 40);
  const auto f = np::render::state_features(clip, 4.0);
  for (int a = 0; a < 60; a += 7) {
    CHECK(np::render::transition_cost(f, a, a) == 0.0);
    for (int b = 0; b < 60; b += 11) {
      CHECK(np::render::transition_cost(f, a, b) == Approx(np::render::transition_cost(f, b, a)).epsilon(1e-12));
      CHECK(np::render::transition_cost(f, a, b) >= np::render::position_distance(f, a, b));
    }
  }
}

TEST_CASE("the cost is the RMS centroid-relative distance in diameters", "[render][transitions]") {
  // Two frames of one noodle: the second is the first shifted by 1 cm (so centroid-relative
  // nothing moved) and then one mass of six moved by 3 mm in z.
  auto clip = np::test::make_clip({{-0.05, 0.0, 0.002, 0.05, 0.0, 0.002, 0.004}}, 0.1, 2);
  for (int i = 0; i < 6; ++i) clip.positions[static_cast<std::size_t>(18 + 3 * i)] += 0.01f;
  clip.positions[18 + 3 * 2 + 2] += 0.003f;
  clip.centroid.clear();  // let the features recompute the true centroids
  const auto f = np::render::state_features(clip, 0.0);
  // Relative positions differ by 3 mm at one mass, minus the centroid's 0.5 mm z shift for all:
  // squared sum = 2.5^2 + 5 * 0.5^2 = 7.5 mm^2 over 6 masses.
  const double expected = std::sqrt(7.5e-6 / 6.0) / 0.004;
  CHECK(np::render::position_distance(f, 0, 1) == Approx(expected).epsilon(1e-5));
  CHECK(np::render::transition_cost(f, 0, 1) == Approx(expected).epsilon(1e-5));  // w = 0
}

TEST_CASE("transitions join frames whose states really are close", "[render][transitions]") {
  const int period = 40;
  const auto clip = np::test::make_stirred_clip(12, 6, 120, period);
  np::render::TransitionOptions o;
  const auto table = np::render::find_transitions(clip, o);
  const auto f = np::render::state_features(clip, o.velocity_weight_frames);
  const int gap = np::render::auto_min_gap_frames(clip.fps);
  REQUIRE(gap == 14);
  REQUIRE_FALSE(table.empty());

  // The median cost over all non-trivial pairs, for scale.
  std::vector<double> all;
  for (int a = 0; a < 120; a += 3) {
    for (int b = a + gap; b < 120; b += 3) all.push_back(np::render::transition_cost(f, a, b));
  }
  std::nth_element(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(all.size() / 2), all.end());
  const double median = all[all.size() / 2];
  CHECK(median > 2.0);  // the fixture really moves

  bool found_period = false;
  for (const auto& t : table) {
    CHECK(std::abs(t.from - t.to) >= gap);
    CHECK(t.cost <= o.max_cost);
    CHECK(t.cost == Approx(np::render::transition_cost(f, t.from, t.to)));
    CHECK(np::render::position_distance(f, t.from, t.to) < 0.2 * median);
    if (t.from == 10 && t.to == 50) {
      found_period = true;
      CHECK(t.cost < 1e-3);  // frames one period apart are the same state
    }
  }
  CHECK(found_period);
  // At most per_frame entries per source frame, sorted by (from, cost).
  for (std::size_t i = 1; i < table.size(); ++i) {
    CHECK(table[i - 1].from <= table[i].from);
    if (table[i - 1].from == table[i].from) CHECK(table[i - 1].cost <= table[i].cost);
  }
  for (int a = 0; a < 120; ++a) {
    const auto n = std::count_if(table.begin(), table.end(), [&](const auto& t) { return t.from == a; });
    CHECK(n <= o.per_frame);
  }
}

TEST_CASE("a clip whose state never comes back has no transitions", "[render][transitions]") {
  const auto clip = np::test::make_stirred_clip(12, 6, 30, 1000);  // a small part of a long period
  const auto table = np::render::find_transitions(clip, {});
  CHECK(table.empty());
  CHECK(np::render::find_transitions(np::test::make_stirred_clip(4, 6, 1, 10), {}).empty());
}
