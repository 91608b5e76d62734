#include "bake/render/capsule_raster.hpp"

#include <algorithm>
#include <cmath>

namespace np::render {

void SampleBuffers::resize(int size_px) {
  size = size_px;
  const std::size_t n = static_cast<std::size_t>(size_px) * static_cast<std::size_t>(size_px);
  top_z.resize(n);
  nx.resize(n);
  ny.resize(n);
  nz.resize(n);
  tx.resize(n);
  ty.resize(n);
  tz.resize(n);
  strand.resize(n);
}

void SampleBuffers::clear() {
  std::fill(top_z.begin(), top_z.end(), kEmptyZ);
  std::fill(strand.begin(), strand.end(), -1);
}

bool capsule_top(double x, double y, const Vec3& p0, const Vec3& p1, double r, double& z, Vec3& n) {
  bool hit = false;
  double best = 0.0;
  Vec3 axis{};  // nearest axis point of the best hit
  const double r2 = r * r;

  // End spheres: z = c_z + sqrt(r^2 - d_xy^2).
  for (const Vec3* c : {&p0, &p1}) {
    const double dx = x - (*c)[0];
    const double dy = y - (*c)[1];
    const double d2 = dx * dx + dy * dy;
    if (d2 <= r2) {
      const double zc = (*c)[2] + std::sqrt(r2 - d2);
      if (!hit || zc > best) {
        hit = true;
        best = zc;
        axis = *c;
      }
    }
  }

  // Lateral surface: with a = p1 - p0, w = (x, y, z) - p0 and s = z - p0z, dist^2 to the axis
  // line is |w|^2 - (w.a)^2 / |a|^2 = r^2, a quadratic in s:
  //   h2 s^2 - 2 k a_z s + (L2 dxy2 - k^2 - L2 r^2) = 0,  h2 = a_x^2 + a_y^2, k = dx a_x + dy a_y.
  // The upper root is the top when its axis parameter t lies on the segment.
  const double ax = p1[0] - p0[0];
  const double ay = p1[1] - p0[1];
  const double az = p1[2] - p0[2];
  const double h2 = ax * ax + ay * ay;
  const double l2 = h2 + az * az;
  if (h2 > 1e-12 * l2 && l2 > 0.0) {
    const double dx = x - p0[0];
    const double dy = y - p0[1];
    const double k = dx * ax + dy * ay;
    const double c = l2 * (dx * dx + dy * dy) - k * k - l2 * r2;
    const double disc = k * k * az * az - h2 * c;
    if (disc >= 0.0) {
      const double s = (k * az + std::sqrt(disc)) / h2;
      const double t = (k + s * az) / l2;
      if (t >= 0.0 && t <= 1.0) {
        const double zc = p0[2] + s;
        if (!hit || zc > best) {
          hit = true;
          best = zc;
          axis = {p0[0] + t * ax, p0[1] + t * ay, p0[2] + t * az};
        }
      }
    }
  }
  if (!hit) return false;
  z = best;
  n = {(x - axis[0]) / r, (y - axis[1]) / r, (best - axis[2]) / r};
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (len > 0.0) n = {n[0] / len, n[1] / len, n[2] / len};
  return true;
}

void draw_capsule(const FrameView& view, const Vec3& p0, const Vec3& p1, double r, std::int32_t strand,
                  SampleBuffers& buf) {
  const int size = buf.size;
  // Rows whose sample centres lie within the projected capsule's y range.
  const double ylo = std::min(p0[1], p1[1]) - r;
  const double yhi = std::max(p0[1], p1[1]) + r;
  const int j0 = std::max(0, static_cast<int>(std::ceil(view.row_of(yhi) - 0.5)));
  const int j1 = std::min(size - 1, static_cast<int>(std::floor(view.row_of(ylo) - 0.5)));
  const double ax = p1[0] - p0[0];
  const double ay = p1[1] - p0[1];
  const double az = p1[2] - p0[2];
  const double len = std::sqrt(ax * ax + ay * ay + az * az);
  const double inv_len = len > 0.0 ? 1.0 / len : 0.0;  // a lone sphere has no direction
  const float t[3] = {static_cast<float>(ax * inv_len), static_cast<float>(ay * inv_len),
                      static_cast<float>(az * inv_len)};
  for (int j = j0; j <= j1; ++j) {
    const double y = view.y_of(j);
    // Conservative x span on this row: the nearest axis point has |y(t) - y| <= r.
    double ta = 0.0;
    double tb = 1.0;
    if (std::abs(ay) > 1e-15) {
      ta = (y - r - p0[1]) / ay;
      tb = (y + r - p0[1]) / ay;
      if (ta > tb) std::swap(ta, tb);
      ta = std::max(ta, 0.0);
      tb = std::min(tb, 1.0);
      if (ta > tb) continue;
    }
    const double xa = p0[0] + ta * ax;
    const double xb = p0[0] + tb * ax;
    const double xlo = std::min(xa, xb) - r;
    const double xhi = std::max(xa, xb) + r;
    const int i0 = std::max(0, static_cast<int>(std::ceil(view.col_of(xlo) - 0.5)));
    const int i1 = std::min(size - 1, static_cast<int>(std::floor(view.col_of(xhi) - 0.5)));
    const std::size_t row = static_cast<std::size_t>(j) * static_cast<std::size_t>(size);
    for (int i = i0; i <= i1; ++i) {
      double z = 0.0;
      Vec3 n{};
      if (!capsule_top(view.x_of(i), y, p0, p1, r, z, n)) continue;
      const std::size_t k = row + static_cast<std::size_t>(i);
      if (static_cast<float>(z) <= buf.top_z[k]) continue;
      buf.top_z[k] = static_cast<float>(z);
      buf.nx[k] = static_cast<float>(n[0]);
      buf.ny[k] = static_cast<float>(n[1]);
      buf.nz[k] = static_cast<float>(n[2]);
      buf.tx[k] = t[0];
      buf.ty[k] = t[1];
      buf.tz[k] = t[2];
      buf.strand[k] = strand;
    }
  }
}

}  // namespace np::render
