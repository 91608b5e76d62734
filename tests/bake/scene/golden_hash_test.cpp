// Golden hashes: each shipped scene, loaded as `bake` loads it, stepped a few steps from its
// initial state, must hash to the pinned value. A change that alters simulation results (on
// purpose or not) fails here and shows the new hash in its diff. bake/sim is deterministic for
// any thread count, so two workers (the parallel paths) pin the same bits as one. The motion
// scenes are the serving until their motion starts at 1 s (so their prefix pins the serving's
// bits again); the pan's pose at every frame of the clip pins their motion.
#include <catch2/catch.hpp>

#include <Eigen/Core>

#include <cinttypes>
#include <cstdio>
#include <string>

#include "bake/scene/scene.hpp"
#include "bake/sim/model.hpp"
#include "bake/sim/spec.hpp"

namespace {

constexpr int kSteps = 6;  // the first steps place, drop and collide: enough to touch each phase

std::string hex(std::uint64_t h) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "0x%016" PRIx64, h);
  return buf;
}

// FNV-1a over the bits of the pan's pose at each frame time (pan_pose is pure: no bake needed).
std::uint64_t pan_path_hash(const np::sim::Model& model, int frames, double fps) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (int f = 0; f < frames; ++f) {
    const np::sim::PanPose pose = np::sim::pan_pose(model, f / fps);
    double v[12];
    Eigen::Map<Eigen::Matrix3d> rotation(v);
    Eigen::Map<Eigen::Vector3d> shift(v + 9);
    rotation = pose.R;
    shift = pose.d;
    const auto* bytes = reinterpret_cast<const unsigned char*>(v);
    for (std::size_t k = 0; k < sizeof v; ++k) h = (h ^ bytes[k]) * 0x100000001b3ull;
  }
  return h;
}

void check_golden(const std::string& config, std::uint64_t pinned, std::uint64_t pinned_path) {
  np::Diagnostics diag;
  const auto scene = np::bake::load_scene(std::string(NP_SOURCE_DIR) + "/configs/" + config, diag);
  REQUIRE(scene.has_value());
  const auto model = np::sim::compile_model(scene->model);
  np::sim::State state = np::sim::initial_state(*model);
  np::sim::Scratch scratch(*model, 2);
  np::sim::Stats stats;
  for (int k = 0; k < kSteps; ++k) np::sim::step(*model, state, scratch, stats);
  const std::uint64_t got = np::sim::state_hash(state);
  INFO("configs/" << config << ": state hash after " << kSteps << " steps is " << hex(got) << ", pinned " << hex(pinned)
                  << ".\nIf the change of results is intended, pin the new value in "
                  << "tests/bake/scene/golden_hash_test.cpp and say why in the commit.");
  CHECK(got == pinned);
  const std::uint64_t path = pan_path_hash(*model, scene->frame_count(), scene->model.fps);
  INFO("pan path hash " << hex(path) << ", pinned " << hex(pinned_path));
  CHECK(path == pinned_path);
}

}  // namespace

TEST_CASE("golden hash: paper") { check_golden("paper.yaml", 0xb013174ca7e1176a, 0xc59c25fc30046925); }
TEST_CASE("golden hash: paper-thesis") { check_golden("paper-thesis.yaml", 0x400ca011f2c96712, 0xc59c25fc30046925); }
TEST_CASE("golden hash: stir") { check_golden("stir.yaml", 0x7cde5c3741962157, 0xd5af4a82eeda5b25); }
TEST_CASE("golden hash: large") { check_golden("large.yaml", 0x816cfc63e8b6fb39, 0xc59c25fc30046925); }
TEST_CASE("golden hash: serving") { check_golden("serving.yaml", 0x8e81546cfed2d7c9, 0xd5af4a82eeda5b25); }
TEST_CASE("golden hash: motion/circle") { check_golden("motion/circle.yaml", 0x8e81546cfed2d7c9, 0x87ef891852dfc5a3); }
TEST_CASE("golden hash: motion/swing-x") {
  check_golden("motion/swing-x.yaml", 0x8e81546cfed2d7c9, 0x531e572b7a092be9);
}
TEST_CASE("golden hash: motion/swing-y") {
  check_golden("motion/swing-y.yaml", 0x8e81546cfed2d7c9, 0x5f75d81837e22285);
}
TEST_CASE("golden hash: motion/toss") { check_golden("motion/toss.yaml", 0x8e81546cfed2d7c9, 0x133ec10242cf9e1e); }
