#include <catch2/catch.hpp>

#include <array>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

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

TEST_CASE("closest_params_batch gives closest_params' bits for every kind of pair and batch size",
          "[segment_distance]") {
  // Pairs of every kind a pile holds: crossing, nearly parallel, collinear end to end, clamped
  // at either end, point-like, identical, and not finite; every batch size up to the maximum
  // (the last vector's spare lanes, and lanes of mixed kinds).
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> u(-0.01, 0.01);
  auto point = [&] { return V(u(rng), u(rng), u(rng)); };
  std::vector<std::array<double, 12>> pairs;
  for (int k = 0; k < 4000; ++k) {
    V p0 = point(), p1 = p0 + 0.25 * point(), q0 = point(), q1 = q0 + 0.25 * point();
    switch (k % 8) {
      case 1: q1 = q0 + (p1 - p0) + 1e-9 * point(); break;               // nearly parallel
      case 2: q0 = p1 + 0.1 * (p1 - p0), q1 = q0 + (p1 - p0); break;     // collinear, end to end
      case 3: p1 = p0; break;                                            // a point
      case 4: q1 = q0; if (k % 16 == 4) p1 = p0; break;                  // a point, or two
      case 5: q0 = p0, q1 = p1; break;                                   // the same segment
      case 6: if (k % 48 == 6) p0.x() = std::numeric_limits<double>::quiet_NaN(); break;
      default: break;                                                    // anything
    }
    std::array<double, 12> e{};
    for (int j = 0; j < 3; ++j) e[j] = p0[j], e[3 + j] = p1[j], e[6 + j] = q0[j], e[9 + j] = q1[j];
    pairs.push_back(e);
  }
  auto same = [](double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; };
  std::size_t next = 0, checked = 0, mismatches = 0;
  for (int size = 1; next + size <= pairs.size(); size = size % np::sim::kClosestBatch + 1) {
    np::sim::ClosestBatch batch;
    batch.n = size;
    for (int j = 0; j < size; ++j) batch.a[j] = pairs[next + j].data(), batch.b[j] = pairs[next + j].data() + 6;
    np::sim::closest_params_batch(batch);
    for (int j = 0; j < size; ++j) {
      const double* p = pairs[next + j].data();
      double s = 0.0, t = 0.0, delta[3];
      const double d2 = np::sim::closest_params(p, p + 3, p + 6, p + 9, s, t, delta);
      const bool ok = same(d2, batch.d2[j]) && same(s, batch.s[j]) && same(t, batch.t[j]) &&
                      same(delta[0], batch.delta[0][j]) && same(delta[1], batch.delta[1][j]) &&
                      same(delta[2], batch.delta[2][j]);
      mismatches += ok ? 0 : 1;
      ++checked;
    }
    next += static_cast<std::size_t>(size);
  }
  CHECK(checked > 3900);
  CHECK(mismatches == 0);
}
