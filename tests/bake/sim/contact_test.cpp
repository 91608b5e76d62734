// SPEC A4: a head-on collision of two segments leaves the relative normal velocity at -e times
// the incoming one, for the impulse model and for the thesis's [3.7]/[3.8]; contacts keep
// segments apart, tools push as infinite masses, squeezed stacks are pushed apart, a noodle
// thrown onto a stack gets extra passes.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <utility>

#include "bake/sim/model_data.hpp"
#include "bake/sim/segment_distance.hpp"
#include "bake/sim/step_phases.hpp"
#include "tests/bake/sim/scenes.hpp"

using namespace np::sim;

namespace {

struct Outcome {
  double incoming = 0.0;  // relative normal velocity before, (v_a - v_b) . z
  double outgoing = 0.0;
  Eigen::Vector3d momentum_before, momentum_after;
  int contacts_seen = 0;
};

// Segment a along x above segment b along y, approaching along z at 2u; no gravity, huge pan.
Outcome head_on(ContactModel model, Integrator integrator, double e, double u) {
  ModelSpec spec = test::small_scene(2, 2);
  spec.pan.radius_m = 1.0;
  spec.noodles.length_m = 0.02;
  spec.noodles.damping = 0.0;
  spec.solver.gravity_m_s2 = 0.0;
  spec.solver.integrator = integrator;
  if (integrator != Integrator::kXpbd) spec.noodles.stretch_stiffness = 50.0;
  spec.contact.model = model;
  spec.contact.restitution = e;
  spec.contact.friction = 0.0;
  auto m = compile_model(spec);
  State st = initial_state(*m);
  st.x.col(0) = Eigen::Vector3d(-0.01, 0.0, 0.506);
  st.x.col(1) = Eigen::Vector3d(0.01, 0.0, 0.506);
  st.x.col(2) = Eigen::Vector3d(0.0, -0.01, 0.5);
  st.x.col(3) = Eigen::Vector3d(0.0, 0.01, 0.5);
  st.v.col(0) = st.v.col(1) = Eigen::Vector3d(0.0, 0.0, -u);
  st.v.col(2) = st.v.col(3) = Eigen::Vector3d(0.0, 0.0, u);
  Outcome out;
  out.incoming = -2.0 * u;
  out.momentum_before = st.v.rowwise().sum();
  Scratch scratch(*m, 1);
  Stats stats;
  for (int k = 0; k < 40; ++k) {
    step(*m, st, scratch, stats);
    out.contacts_seen += stats.contacts;
  }
  out.outgoing = 0.5 * (st.v(2, 0) + st.v(2, 1)) - 0.5 * (st.v(2, 2) + st.v(2, 3));
  out.momentum_after = st.v.rowwise().sum();
  return out;
}

}  // namespace

TEST_CASE("impulse model: head-on restitution is exactly -e", "[contact][impulse]") {
  for (double e : {0.0, 0.3, 0.8, 1.0}) {
    const Outcome o = head_on(ContactModel::kImpulse, Integrator::kXpbd, e, 0.5);
    INFO("e = " << e);
    REQUIRE(o.contacts_seen > 0);
    CHECK(o.outgoing == Approx(-e * o.incoming).margin(1e-9));
    CHECK((o.momentum_after - o.momentum_before).norm() < 1e-12);
  }
}

TEST_CASE("impulse model with symplectic Euler: head-on restitution is -e", "[contact][impulse]") {
  const Outcome o = head_on(ContactModel::kImpulse, Integrator::kSymplecticEuler, 0.5, 0.3);
  REQUIRE(o.contacts_seen > 0);
  CHECK(o.outgoing == Approx(0.5 * 0.6).margin(1e-9));
}

TEST_CASE("thesis model [3.7]/[3.8]: head-on restitution is exactly -e", "[contact][thesis]") {
  for (double e : {0.0, 0.5, 1.0}) {
    const Outcome o = head_on(ContactModel::kThesis, Integrator::kXpbd, e, 0.5);
    INFO("e = " << e);
    REQUIRE(o.contacts_seen > 0);
    CHECK(o.outgoing == Approx(-e * o.incoming).margin(1e-9));
    CHECK((o.momentum_after - o.momentum_before).norm() < 1e-12);
  }
}

TEST_CASE("impulse model: contacts keep segments apart at high speed (no tunnelling)", "[contact][impulse]") {
  // 6 m/s closing speed: 6.7 mm per substep, over three times the contact distance.
  const Outcome o = head_on(ContactModel::kImpulse, Integrator::kXpbd, 0.0, 3.0);
  REQUIRE(o.contacts_seen > 0);
  CHECK(o.outgoing == Approx(0.0).margin(1e-9));  // e = 0: they stop along the normal
}

TEST_CASE("a chopstick pushes a noodle segment as an infinite mass", "[contact][tools]") {
  ModelSpec spec = test::small_scene(1, 2);
  spec.noodles.length_m = 0.02;
  spec.contact.restitution = 0.0;
  ToolSpec t;
  t.path = PathKind::kKeyframes;
  t.keyframes = {{0.0, -0.05, 0.0}, {1.0, 0.05, 0.0}};  // 0.1 m/s along +x
  spec.tools = {t};
  auto m = compile_model(spec);
  State st = initial_state(*m);
  st.x.col(0) = Eigen::Vector3d(0.0, -0.01, m->noodle_radius_m);
  st.x.col(1) = Eigen::Vector3d(0.0, 0.01, m->noodle_radius_m);
  Scratch scratch(*m, 1);
  Stats stats;
  const int steps = static_cast<int>(0.9 / m->dt_s);
  for (int k = 0; k < steps; ++k) step(*m, st, scratch, stats);
  // The tool reached x = 0.04; the noodle is ahead of it by at least the reach.
  const double reach = t.radius_m + 0.5 * m->contact_distance_m;
  const double tool_x = st.tool(0, 0);
  CHECK(tool_x == Approx(0.04).margin(1e-3));
  CHECK(st.x(0, 0) >= tool_x + reach - 1e-4);
  CHECK(st.x(0, 1) >= tool_x + reach - 1e-4);
}

namespace {

// A column of `layers` one-segment noodles crossing at the pan's centre (along x and y in
// turn), each overlapping the one below by `overlap` D, at rest. Returns the closest distance
// between neighbouring layers after one step (in D) and that step's interpenetration count.
std::pair<double, int> squeezed_stack(int layers, double overlap) {
  ModelSpec spec = test::small_scene(layers, 2);
  spec.noodles.length_m = 0.02;
  auto m = compile_model(spec);
  State st = initial_state(*m);
  const double D = m->contact_distance_m;
  for (int k = 0; k < layers; ++k) {
    const Eigen::Vector3d c(0.0, 0.0, m->noodle_radius_m + k * (1.0 - overlap) * D);
    const Eigen::Vector3d half = k % 2 == 0 ? Eigen::Vector3d(0.01, 0.0, 0.0) : Eigen::Vector3d(0.0, 0.01, 0.0);
    st.x.col(2 * k) = c - half;
    st.x.col(2 * k + 1) = c + half;
  }
  st.v.setZero();
  Scratch scratch(*m, 1);
  Stats stats;
  step(*m, st, scratch, stats);
  double closest = std::numeric_limits<double>::infinity();
  for (int k = 0; k + 1 < layers; ++k) {
    double s = 0.0, t = 0.0, d[3];
    closest = std::min(closest, std::sqrt(closest_params(st.x, 2 * k, 2 * k + 2, s, t, d)) / D);
  }
  return {closest, stats.interpenetrations};
}

}  // namespace

TEST_CASE("impulse model: a squeezed stack gets passes until no contact is deep", "[contact][impulse]") {
  // Gauss-Seidel pushes a stack apart one layer per pass; the two passes of a resting pile
  // leave 8 layers overlapping by 0.6 D at 0.70 D and 16 of them interpenetrating (7 pairs
  // closer than D / 2), so the passes go on while a contact is deeper than D / 4.
  const auto [closest8, ip8] = squeezed_stack(8, 0.6);
  CHECK(closest8 > 0.9);
  CHECK(ip8 == 0);
  const auto [closest16, ip16] = squeezed_stack(16, 0.6);
  CHECK(closest16 > 0.5);
  CHECK(ip16 == 0);
}

TEST_CASE("impulse model: a noodle flicked onto a resting stack gets a landing's passes", "[contact][impulse]") {
  // 16 one-segment layers resting on the floor (crossing in turn, D apart), 40 noodles lying far
  // off, and one more thrown down onto the stack at 8 m/s (36 mm a step): too few fast masses
  // for a falling pile, so only the thrown noodle's contacts are "hot" and get four passes
  // visiting every one of them. Measured, closest distance between neighbouring layers over
  // 120 steps: 0.63 D; 0.72 D with four passes over every contact (what every fast mass got
  // before); 0.26 D with the two passes of a pile at rest. All three fall in the first step
  // (over the later 119: 0.85, 0.87 and 0.82 D).
  constexpr int kLayers = 16;
  constexpr int kOthers = 40;
  ModelSpec spec = test::small_scene(kLayers + kOthers + 1, 2);
  spec.noodles.length_m = 0.02;
  auto m = compile_model(spec);
  State st = initial_state(*m);
  const double D = m->contact_distance_m;
  const double r = m->noodle_radius_m;
  auto lay = [&](int n, const Eigen::Vector3d& c, const Eigen::Vector3d& half) {
    st.x.col(2 * n) = c - half;
    st.x.col(2 * n + 1) = c + half;
  };
  const Eigen::Vector3d along_x(0.01, 0.0, 0.0), along_y(0.0, 0.01, 0.0);
  for (int k = 0; k < kLayers; ++k) lay(k, {0.0, 0.0, r + k * D * 1.0001}, k % 2 == 0 ? along_x : along_y);
  for (int k = 0; k < kOthers; ++k) {
    const double a = 2.0 * 3.141592653589793 * k / kOthers;
    lay(kLayers + k, {0.12 * std::cos(a), 0.12 * std::sin(a), r}, {-0.01 * std::sin(a), 0.01 * std::cos(a), 0.0});
  }
  const int thrown = kLayers + kOthers;
  lay(thrown, {0.002, 0.001, r + (kLayers + 0.5) * D}, along_x);
  st.v.setZero();
  st.v.col(2 * thrown) = st.v.col(2 * thrown + 1) = Eigen::Vector3d(0.0, 0.0, -8.0);
  Scratch scratch(*m, 1);
  auto& w = scratch.impl();
  Stats stats;
  // The closest distance between neighbouring layers (the thrown noodle the top one), in D.
  auto closest_layers = [&] {
    double closest = std::numeric_limits<double>::infinity();
    for (int a = 0; a < kLayers; ++a) {
      double s = 0.0, t = 0.0, d[3];
      const int b = a + 1 == kLayers ? thrown : a + 1;
      closest = std::min(closest, std::sqrt(closest_params(st.x, 2 * a, 2 * b, s, t, d)) / D);
    }
    return closest;
  };
  step(*m, st, scratch, stats);
  double closest = closest_layers();  // the impact: the closest of the run falls in this step
  // The first step: the thrown noodle alone is hot, and its contacts are the groups' last.
  REQUIRE(w.schedule.hot_strands == std::vector<std::int32_t>{thrown});
  int hot_contacts = 0;
  for (int g = 0; g < kContactGroups; ++g)
    for (auto k = w.contact_group[uz(g)]; k < w.contact_group[uz(g) + 1]; ++k) {
      const Contact& c = w.contacts[uz(k)];
      const bool touches = c.ia == 2 * thrown || c.ib == 2 * thrown;
      CHECK(touches == (k >= w.contact_hot[uz(g)]));
      hot_contacts += touches ? 1 : 0;
    }
  CHECK(hot_contacts >= 1);
  for (int k = 1; k < 120; ++k) {
    step(*m, st, scratch, stats);
    closest = std::min(closest, closest_layers());
  }
  CHECK(closest > 0.55);
  CHECK(w.schedule.hot_strands.empty());  // at rest again
  CHECK(stats.finite);
}
