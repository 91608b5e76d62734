// Cross-clip transitions (bake/render/set_transitions.hpp) against a brute-force reference
// written straight from docs/set-format.md's definition.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <tuple>

#include "bake/render/set_transitions.hpp"
#include "tests/bake/render/clip_fixtures.hpp"

namespace {

using np::render::SetClipFeatures;
using np::render::SetTransitionOptions;

/// The definition, read off the clip with no shared code: pan-frame positions relative to the
/// pan-frame centroid, central differences within [first, first + count).
double reference_cost(const np::clip::Clip& a, int fa, int ka, int na, const np::clip::Clip& b, int fb, int kb, int nb,
                      double w) {
  const int p = a.mass_count();
  auto rel = [p](const np::clip::Clip& c, int f) {
    std::vector<float> x(static_cast<std::size_t>(p) * 3);
    c.pan_frame_positions(f, x.data());
    const auto cen = c.pan_frame_centroid(f);
    std::vector<double> r(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) r[i] = x[i] - cen[i % 3];
    return r;
  };
  auto vel = [&](const np::clip::Clip& c, int first, int k, int n) {
    const int lo = std::max(0, k - 1), hi = std::min(n - 1, k + 1);
    const std::vector<double> x0 = rel(c, first + lo), x1 = rel(c, first + hi);
    std::vector<double> v(x0.size(), 0.0);
    for (std::size_t i = 0; i < v.size() && hi > lo; ++i) v[i] = (x1[i] - x0[i]) / (hi - lo);
    return v;
  };
  const auto xa = rel(a, fa + ka), xb = rel(b, fb + kb), va = vel(a, fa, ka, na), vb = vel(b, fb, kb, nb);
  double sx = 0.0, sv = 0.0;
  for (std::size_t i = 0; i < xa.size(); ++i) {
    sx += (xa[i] - xb[i]) * (xa[i] - xb[i]);
    sv += (va[i] - vb[i]) * (va[i] - vb[i]);
  }
  double da = 0.0, db = 0.0;
  for (float d : a.diameter_m) da += static_cast<double>(d) / static_cast<double>(a.diameter_m.size());
  for (float d : b.diameter_m) db += static_cast<double>(d) / static_cast<double>(b.diameter_m.size());
  return std::sqrt(sx / p + w * w * sv / p) / (0.5 * (da + db));
}

/// `c` moved by a rigid pan pose per frame (rotation about z by `deg` plus a translation), with
/// the pose recorded: in the pan's frame it is `c` again.
np::clip::Clip carried_by_pan(np::clip::Clip c, double deg, double tx, double ty) {
  const double h = 0.5 * deg * 3.141592653589793 / 180.0;
  const double cs = std::cos(2 * h), sn = std::sin(2 * h);
  const auto move = [&](float* p) {
    const double x = p[0], y = p[1];
    p[0] = static_cast<float>(cs * x - sn * y + tx);
    p[1] = static_cast<float>(sn * x + cs * y + ty);
  };
  for (std::size_t i = 0; i < c.positions.size(); i += 3) move(&c.positions[i]);
  for (std::size_t i = 0; i < c.centroid.size(); i += 3) move(&c.centroid[i]);
  for (int f = 0; f < c.frame_count(); ++f) {
    for (double v : {tx, ty, 0.0, std::cos(h), 0.0, 0.0, std::sin(h)}) c.pan_pose.push_back(v);
  }
  return c;
}

bool same_list(const std::vector<np::atlas::SetTransition>& x, const std::vector<np::atlas::SetTransition>& y) {
  if (x.size() != y.size()) return false;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (std::tie(x[i].from_clip, x[i].from_frame, x[i].to_clip, x[i].to_frame, x[i].cost) !=
        std::tie(y[i].from_clip, y[i].from_frame, y[i].to_clip, y[i].to_frame, y[i].cost))
      return false;
  }
  return true;
}

}  // namespace

TEST_CASE("set transitions: two clips of one scene and seed cost 0 at equal frames", "[set_transitions]") {
  const np::clip::Clip c = np::test::make_stirred_clip(6, 8, 24, 24);
  const SetClipFeatures f = np::render::set_clip_features(c, 0, 24);
  for (int k = 0; k < 24; ++k) CHECK(np::render::set_transition_cost(f, k, f, k, 4.0) == 0.0);
  SetTransitionOptions o;
  o.per_frame = 1;
  const auto t = np::render::find_set_transitions({f, f}, o, 1);
  REQUIRE(t.size() == 48);  // every frame of each clip finds its twin, and only it
  for (const auto& x : t) {
    CHECK(x.from_frame == x.to_frame);
    CHECK(x.cost == 0.0);
    CHECK(x.from_clip != x.to_clip);
  }
}

TEST_CASE("set transitions: a clip carried by the moving pan matches itself in the pan's frame", "[set_transitions]") {
  const np::clip::Clip c = np::test::make_stirred_clip(6, 8, 20, 20);
  const np::clip::Clip moved = carried_by_pan(c, 30.0, 0.02, -0.01);
  const SetClipFeatures a = np::render::set_clip_features(c, 0, 20);
  const SetClipFeatures b = np::render::set_clip_features(moved, 0, 20);
  for (int k = 0; k < 20; ++k) CHECK(np::render::set_transition_cost(a, k, b, k, 4.0) == Approx(0.0).margin(1e-4));
  CHECK(np::render::set_transition_cost(a, 0, b, 10, 4.0) > 1.0);  // half a period apart differs
}

TEST_CASE("set transitions: a shifted copy costs the same (centroid alignment)", "[set_transitions]") {
  const np::clip::Clip a = np::test::make_stirred_clip(5, 7, 30, 17);
  const np::clip::Clip b = np::test::make_stirred_clip(5, 7, 30, 23);
  np::clip::Clip shifted = b;
  for (std::size_t i = 0; i < shifted.positions.size(); ++i)
    shifted.positions[i] += i % 3 == 0 ? 0.03f : i % 3 == 1 ? -0.02f : 0.01f;
  for (std::size_t i = 0; i < shifted.centroid.size(); ++i)
    shifted.centroid[i] += i % 3 == 0 ? 0.03f : i % 3 == 1 ? -0.02f : 0.01f;
  const SetClipFeatures fa = np::render::set_clip_features(a, 0, 30);
  const SetClipFeatures fb = np::render::set_clip_features(b, 0, 30);
  const SetClipFeatures fs = np::render::set_clip_features(shifted, 0, 30);
  for (int k = 0; k < 30; k += 3) {
    for (int l = 0; l < 30; l += 5) {
      CHECK(np::render::set_transition_cost(fa, k, fs, l, 4.0) ==
            Approx(np::render::set_transition_cost(fa, k, fb, l, 4.0)).margin(1e-4));
    }
  }
}

TEST_CASE("set transitions: costs and choices agree with a brute-force reference", "[set_transitions]") {
  const np::clip::Clip a = np::test::make_stirred_clip(5, 7, 26, 13);
  const np::clip::Clip b = carried_by_pan(np::test::make_stirred_clip(5, 7, 30, 19), 10.0, 0.01, 0.0);
  const int fa = 2, na = 22, fb = 0, nb = 30;  // clip a's atlas starts at clip frame 2
  SetTransitionOptions o;
  o.per_frame = 2;
  // A bound at the lower octile of all costs makes some source frames keep two targets, some one, some none.
  std::vector<double> all;
  for (int k = 0; k < na; ++k) {
    for (int l = 0; l < nb; ++l) all.push_back(reference_cost(a, fa, k, na, b, fb, l, nb, o.velocity_weight_frames));
  }
  std::nth_element(all.begin(), all.begin() + static_cast<std::ptrdiff_t>(all.size() / 8), all.end());
  o.max_cost = all[all.size() / 8];
  const auto t = np::render::find_set_transitions(
      {np::render::set_clip_features(a, fa, na), np::render::set_clip_features(b, fb, nb)}, o, 2);
  REQUIRE(!t.empty());
  for (int from = 0; from < 2; ++from) {
    const np::clip::Clip& src = from == 0 ? a : b;
    const np::clip::Clip& dst = from == 0 ? b : a;
    const int sf = from == 0 ? fa : fb, sn = from == 0 ? na : nb, df = from == 0 ? fb : fa, dn = from == 0 ? nb : na;
    for (int k = 0; k < sn; ++k) {
      std::vector<std::pair<double, int>> costs;  // the reference: every target, cheapest first
      for (int l = 0; l < dn; ++l)
        costs.emplace_back(reference_cost(src, sf, k, sn, dst, df, l, dn, o.velocity_weight_frames), l);
      std::sort(costs.begin(), costs.end());
      std::vector<std::pair<double, int>> kept;
      for (const auto& x : t) {
        if (x.from_clip == from && x.from_frame == k) kept.emplace_back(x.cost, x.to_frame);
      }
      std::size_t expect = 0;
      while (expect < 2 && expect < costs.size() && costs[expect].first <= o.max_cost) ++expect;
      REQUIRE(kept.size() == expect);
      for (std::size_t i = 0; i < kept.size(); ++i) {
        CHECK(kept[i].second == costs[i].second);
        CHECK(kept[i].first == Approx(costs[i].first).epsilon(1e-9));
      }
    }
  }
}

TEST_CASE("set transitions: the result does not depend on the thread count", "[set_transitions]") {
  std::vector<SetClipFeatures> f;
  for (int period : {11, 13, 17, 19})
    f.push_back(np::render::set_clip_features(np::test::make_stirred_clip(4, 6, 25, period), 0, 25));
  SetTransitionOptions o;
  o.max_cost = 4.0;
  const auto one = np::render::find_set_transitions(f, o, 1);
  CHECK(!one.empty());
  CHECK(same_list(one, np::render::find_set_transitions(f, o, 3)));
  CHECK(same_list(one, np::render::find_set_transitions(f, o, 8)));
  for (std::size_t i = 1; i < one.size(); ++i) {
    CHECK(std::tie(one[i - 1].from_clip, one[i - 1].from_frame, one[i - 1].cost, one[i - 1].to_clip,
                   one[i - 1].to_frame) <=
          std::tie(one[i].from_clip, one[i].from_frame, one[i].cost, one[i].to_clip, one[i].to_frame));
  }
}

TEST_CASE("set transitions: per_pair keeps the cheapest and min_gap_frames spreads them", "[set_transitions]") {
  const SetClipFeatures a = np::render::set_clip_features(np::test::make_stirred_clip(4, 6, 40, 40), 0, 40);
  SetTransitionOptions o;
  o.max_cost = 100.0;
  o.per_frame = 1;
  const auto all = np::render::find_set_transitions({a, a}, o, 1);
  REQUIRE(all.size() == 80);
  o.per_pair = 5;
  o.min_gap_frames = 6;
  const auto few = np::render::find_set_transitions({a, a}, o, 1);
  REQUIRE(few.size() == 10);
  for (const auto& x : few) {
    CHECK(x.cost == 0.0);
    for (const auto& y : few) {
      if (&x != &y && x.from_clip == y.from_clip) CHECK(std::abs(x.from_frame - y.from_frame) >= 6);
    }
  }
}
