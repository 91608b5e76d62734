#include <catch2/catch.hpp>

#include "bake/sim/segment_distance.hpp"

using np::sim::closest_points;
using V = Eigen::Vector3d;

TEST_CASE("closest points of crossing, parallel and end-to-end segments", "[segment_distance]") {
  // Crossing at right angles, 0.3 apart in z, at the middles.
  auto c = closest_points(V(-1, 0, 0.3), V(1, 0, 0.3), V(0, -1, 0), V(0, 1, 0));
  CHECK(c.distance == Approx(0.3));
  CHECK(c.s == Approx(0.5));
  CHECK(c.t == Approx(0.5));
  CHECK(c.delta.z() == Approx(0.3));
  // Parallel, overlapping: distance is the gap.
  c = closest_points(V(0, 0, 0), V(1, 0, 0), V(0.5, 0.2, 0), V(1.5, 0.2, 0));
  CHECK(c.distance == Approx(0.2));
  // Collinear, apart end to end.
  c = closest_points(V(0, 0, 0), V(1, 0, 0), V(3, 0, 0), V(4, 0, 0));
  CHECK(c.distance == Approx(2.0));
  CHECK(c.s == Approx(1.0));
  CHECK(c.t == Approx(0.0));
  // Skew, closest point clamped to an endpoint of the second.
  c = closest_points(V(0, 0, 0), V(1, 0, 0), V(2, 1, 0), V(2, 2, 0));
  CHECK(c.distance == Approx(std::sqrt(2.0)));
  // Degenerate (a point).
  c = closest_points(V(0, 0, 1), V(0, 0, 1), V(-1, 0, 0), V(1, 0, 0));
  CHECK(c.distance == Approx(1.0));
  CHECK(c.t == Approx(0.5));
}
