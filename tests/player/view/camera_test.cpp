#include <catch2/catch.hpp>

#include "player/view/camera.hpp"

using namespace np::view;

TEST_CASE("the camera sees the pan centre in the middle column and in the lower-middle of the frame", "[view]") {
  const Camera c = Camera::make(CameraSettings{}, 320, 240);
  const auto centre = c.project({0.0, 0.0, 0.0}, 320, 240);
  REQUIRE(centre);
  CHECK(centre->x() == Approx(160.0).margin(0.01));
  CHECK(centre->y() > 100.0);
  CHECK(centre->y() < 180.0);
  // The near rim (-y, towards the viewer) is lower on screen than the far rim.
  const auto near_rim = c.project({0.0, -0.1625, 0.0}, 320, 240);
  const auto far_rim = c.project({0.0, 0.1625, 0.0}, 320, 240);
  REQUIRE(near_rim);
  REQUIRE(far_rim);
  CHECK(near_rim->y() > far_rim->y());
  // Left stays left.
  const auto left = c.project({-0.1, 0.0, 0.0}, 320, 240);
  REQUIRE(left);
  CHECK(left->x() < 160.0);
}

TEST_CASE("pixel_to_floor inverts project on the floor plane", "[view]") {
  const Camera c = Camera::make(CameraSettings{}, 1280, 720);
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0.05, -0.07, 0.0), Eigen::Vector3d(-0.12, 0.1, 0.0)}) {
    const auto px = c.project(p, 1280, 720);
    REQUIRE(px);
    const auto back = c.pixel_to_floor(px->x(), px->y(), 1280, 720);
    REQUIRE(back);
    CHECK((*back - p).norm() < 1e-4);
  }
  // The top row looks beyond the far rim.
  const auto far = c.pixel_to_floor(640, 0, 1280, 720);
  CHECK((!far || far->y() > 0.1625));
}
