#include <catch2/catch.hpp>

#include <cmath>

#include "bake/render/capsule_raster.hpp"

using np::render::Vec3;

namespace {

/// Highest z on the vertical line through (x, y) within r of segment p0-p1, by brute force.
bool brute_top(double x, double y, const Vec3& p0, const Vec3& p1, double r, double& top) {
  bool hit = false;
  for (int k = 0; k <= 20000; ++k) {
    const double z = -0.05 + 0.1 * k / 20000.0;
    const double w[3] = {x - p0[0], y - p0[1], z - p0[2]};
    const double a[3] = {p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2]};
    const double l2 = a[0] * a[0] + a[1] * a[1] + a[2] * a[2];
    double t = l2 > 0 ? (w[0] * a[0] + w[1] * a[1] + w[2] * a[2]) / l2 : 0.0;
    t = std::clamp(t, 0.0, 1.0);
    const double d[3] = {w[0] - t * a[0], w[1] - t * a[1], w[2] - t * a[2]};
    if (d[0] * d[0] + d[1] * d[1] + d[2] * d[2] <= r * r) {
      hit = true;
      top = z;
    }
  }
  return hit;
}

}  // namespace

TEST_CASE("capsule_top of a horizontal capsule is the circle's top", "[render][raster]") {
  const double r = 0.002;
  double z = 0;
  Vec3 n{};
  REQUIRE(np::render::capsule_top(0.01, 0.0, {0, 0, r}, {0.05, 0, r}, r, z, n));
  CHECK(z == Approx(2 * r).margin(1e-12));
  CHECK(n[2] == Approx(1.0).margin(1e-12));
  REQUIRE(np::render::capsule_top(0.01, 0.001, {0, 0, r}, {0.05, 0, r}, r, z, n));
  CHECK(z == Approx(r + std::sqrt(r * r - 0.001 * 0.001)).margin(1e-12));
  CHECK(n[1] == Approx(0.5).margin(1e-9));  // sin 30 degrees
  CHECK(std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) == Approx(1.0).margin(1e-12));
  CHECK_FALSE(np::render::capsule_top(0.01, 0.0021, {0, 0, r}, {0.05, 0, r}, r, z, n));
  // Beyond the end: the end sphere.
  REQUIRE(np::render::capsule_top(0.0515, 0.0, {0, 0, r}, {0.05, 0, r}, r, z, n));
  CHECK(z == Approx(r + std::sqrt(r * r - 0.0015 * 0.0015)).margin(1e-12));
  CHECK(n[0] > 0.7);
}

TEST_CASE("capsule_top of sloped and vertical capsules matches brute force", "[render][raster]") {
  const double r = 0.003;
  const Vec3 cases[][2] = {{{0, 0, 0.003}, {0.02, 0.01, 0.012}},   // sloped
                           {{0, 0, 0.003}, {0.001, 0.0, 0.03}},    // steep
                           {{0, 0, 0.003}, {0.0, 0.0, 0.02}},      // vertical
                           {{0.01, 0.002, 0.02}, {0, 0, 0.003}}};  // reversed
  for (const auto& c : cases) {
    for (double x = -0.004; x <= 0.024; x += 0.0013) {
      for (double y = -0.004; y <= 0.014; y += 0.0011) {
        double z = 0, brute = 0;
        Vec3 n{};
        const bool hit = np::render::capsule_top(x, y, c[0], c[1], r, z, n);
        const bool bhit = brute_top(x, y, c[0], c[1], r, brute);
        if (bhit && hit) {
          CHECK(z == Approx(brute).margin(2e-5));
          CHECK(std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) == Approx(1.0).margin(1e-9));
          CHECK(n[2] >= -1e-9);  // a top surface faces up
        } else if (hit != bhit) {
          // Only a grazing line may disagree (by the brute force's step): it hits a slightly
          // fatter capsule and misses a slightly thinner one.
          double zz = 0;
          CHECK(np::render::capsule_top(x, y, c[0], c[1], r * 1.01, zz, n));
          CHECK_FALSE(np::render::capsule_top(x, y, c[0], c[1], r * 0.99, zz, n));
        }
      }
    }
  }
}

TEST_CASE("draw_capsule keeps the top-most surface per sample", "[render][raster]") {
  np::render::SampleBuffers buf;
  buf.resize(100);
  buf.clear();
  const np::render::FrameView view{100, 0.1, 0.0, 0.0};  // 1 mm per sample
  const double r = 0.002;
  np::render::draw_capsule(view, {-0.04, 0, r}, {0.04, 0, r}, r, 0, buf);        // along x, on the floor
  np::render::draw_capsule(view, {0, -0.04, 3 * r}, {0, 0.04, 3 * r}, r, 1, buf);  // along y, on top
  np::render::draw_capsule(view, {0.02, -0.04, r * 0.5}, {0.02, 0.04, r * 0.5}, r, 2, buf);  // along y, lower
  const auto at = [&](int i, int j) { return static_cast<std::size_t>(j) * 100 + static_cast<std::size_t>(i); };
  CHECK(buf.strand[at(50, 50)] == 1);
  CHECK(buf.top_z[at(50, 50)] == Approx(3 * r + std::sqrt(r * r - 0.0005 * 0.0005)).margin(1e-7));
  CHECK(buf.strand[at(70, 50)] == 0);  // x = 0.0205: strand 0 (top 2r) over strand 2 (top 1.5r)
  CHECK(buf.strand[at(70, 45)] == 2);  // away from strand 0, strand 2 shows
  CHECK(buf.strand[at(10, 10)] == -1);
  CHECK(buf.top_z[at(10, 10)] == np::render::kEmptyZ);
}

TEST_CASE("draw_capsule gives its samples the segment's direction as their tangent", "[render][raster]") {
  np::render::SampleBuffers buf;
  buf.resize(100);
  buf.clear();
  const np::render::FrameView view{100, 0.1, 0.0, 0.0};
  const double r = 0.002;
  np::render::draw_capsule(view, {-0.03, -0.04, r}, {0.03, 0.04, 3 * r}, r, 0, buf);  // rises along (3, 4, 0.2)
  np::render::draw_capsule(view, {0.04, 0.04, r}, {0.04, 0.04, r}, r, 1, buf);       // a lone sphere
  const std::size_t axis = 50 * 100 + 50;
  REQUIRE(buf.strand[axis] == 0);
  const double len = std::sqrt(0.06 * 0.06 + 0.08 * 0.08 + 0.004 * 0.004);
  CHECK(buf.tx[axis] == Approx(0.06 / len).epsilon(1e-6));
  CHECK(buf.ty[axis] == Approx(0.08 / len).epsilon(1e-6));
  CHECK(buf.tz[axis] == Approx(0.004 / len).epsilon(1e-6));
  const std::size_t ball = 10 * 100 + 90;  // x = 0.0405, y = 0.0395
  REQUIRE(buf.strand[ball] == 1);
  CHECK(buf.tx[ball] == 0.0f);
  CHECK(buf.ty[ball] == 0.0f);
  CHECK(buf.tz[ball] == 0.0f);
}
