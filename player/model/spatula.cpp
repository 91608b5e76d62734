/// \file spatula.cpp
/// B9: a vertical rectangular blade sweeping through the food (thesis §2.7): convex-hull
/// interference [2.26], swept removal [2.27][2.28], re-addition in front as a quarter-elliptic
/// cylinder [2.29]-[2.31] holding exactly the removed volume.

#include <algorithm>
#include <cmath>

#include "player/model/stages.hpp"

namespace np::food {

std::array<Eigen::Vector3d, 4> spatula_corners(const Model& model, const SpatulaInput& spatula) {
  const SpatulaConfig& sp = model.config.spatula;
  const Eigen::Vector3d w(std::cos(spatula.yaw_rad), std::sin(spatula.yaw_rad), 0.0);
  const Eigen::Vector3d up(0.0, 0.0, sp.height_m);
  const Eigen::Vector3d left = spatula.position_m - 0.5 * sp.width_m * w;
  const Eigen::Vector3d right = spatula.position_m + 0.5 * sp.width_m * w;
  return {left, right, Eigen::Vector3d(right + up), Eigen::Vector3d(left + up)};
}

namespace detail {

namespace {

/// The swept hull of the blade's bottom and top edges between two poses. The blade is vertical,
/// so its contact vertices come in vertical pairs: the hull's lower surface is the lower convex
/// envelope of the four bottom vertices and its upper surface the upper envelope of the tops.
/// Each envelope is the max (min) of the planes of the triangles it is made of, each plane in
/// [2.26]'s form z = A_z - (n_x (x - A_x) + n_y (y - A_y)) / n_z.
struct SweptHull {
  std::array<Eigen::Vector2d, 4> q;  // projected vertices
  std::array<double, 4> z_low{};     // bottom-edge heights
  std::array<double, 4> z_high{};    // top-edge heights
  struct Plane {
    Eigen::Vector2d a;
    double az, gx, gy;  // z = az + gx (x - ax) + gy (y - ay), i.e. gx = -n_x / n_z
  };
  std::array<std::array<int, 3>, 4> tri{};
  std::array<Plane, 4> lower{}, upper{};
  std::array<bool, 4> tri_ok{}, lower_ok{}, upper_ok{};

  static Plane plane(const Eigen::Vector2d& a, double az, const Eigen::Vector2d& b, double bz,
                     const Eigen::Vector2d& c, double cz) {
    // n = (b - a, bz - az) x (c - a, cz - az); [2.26] with A = a.
    const Eigen::Vector3d u(b.x() - a.x(), b.y() - a.y(), bz - az), v(c.x() - a.x(), c.y() - a.y(), cz - az);
    const Eigen::Vector3d n = u.cross(v);
    return {a, az, -n.x() / n.z(), -n.y() / n.z()};
  }
  static double eval(const Plane& p, const Eigen::Vector2d& x) {
    return p.az + p.gx * (x.x() - p.a.x()) + p.gy * (x.y() - p.a.y());
  }

  bool build(double eps_area, double eps_z) {
    bool any = false;
    for (int skip = 0; skip < 4; ++skip) {
      std::array<int, 3> t{};
      int k = 0;
      for (int v = 0; v < 4; ++v)
        if (v != skip) t[k++] = v;
      tri[skip] = t;
      const Eigen::Vector2d e1 = q[t[1]] - q[t[0]], e2 = q[t[2]] - q[t[0]];
      const double area2 = e1.x() * e2.y() - e1.y() * e2.x();
      tri_ok[skip] = std::abs(area2) > eps_area;
      if (!tri_ok[skip]) continue;
      any = true;
      lower[skip] = plane(q[t[0]], z_low[t[0]], q[t[1]], z_low[t[1]], q[t[2]], z_low[t[2]]);
      upper[skip] = plane(q[t[0]], z_high[t[0]], q[t[1]], z_high[t[1]], q[t[2]], z_high[t[2]]);
      // A triangle is a facet of the lower (upper) envelope when the fourth vertex is not below (above) it.
      lower_ok[skip] = z_low[skip] >= eval(lower[skip], q[skip]) - eps_z;
      upper_ok[skip] = z_high[skip] <= eval(upper[skip], q[skip]) + eps_z;
    }
    return any;
  }

  // The floor projection of the hull as a counter-clockwise convex polygon (Andrew's monotone chain).
  std::array<Eigen::Vector2d, 4> poly;
  int poly_n = 0;
  bool flat = false;  // both poses at one height: every facet is horizontal

  static double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  }
  void build_polygon() {
    std::array<Eigen::Vector2d, 4> p = q;
    std::sort(p.begin(), p.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
      return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
    });
    std::array<Eigen::Vector2d, 8> h;
    int k = 0;
    for (int i = 0; i < 4; ++i) {  // lower chain
      while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 0.0) --k;
      h[k++] = p[i];
    }
    for (int i = 2, t = k + 1; i >= 0; --i) {  // upper chain
      while (k >= t && cross(h[k - 2], h[k - 1], p[i]) <= 0.0) --k;
      h[k++] = p[i];
    }
    poly_n = std::min(4, k - 1);
    for (int i = 0; i < poly_n; ++i) poly[i] = h[i];
    flat = std::abs(z_low[0] - z_low[2]) <= 1e-12;
  }

  bool inside(const Eigen::Vector2d& x, double eps) const {
    if (poly_n < 3) return false;
    for (int i = 0; i < poly_n; ++i)
      if (cross(poly[i], poly[(i + 1) % poly_n], x) < -eps) return false;
    return true;
  }

  /// h_low, h_high of the vertical line through x ([2.26] on every facet).
  void heights(const Eigen::Vector2d& x, double& h_low, double& h_high) const {
    if (flat) {
      h_low = z_low[0];
      h_high = z_high[0];
      return;
    }
    h_low = -1e300;
    h_high = 1e300;
    for (int s = 0; s < 4; ++s) {
      if (lower_ok[s]) h_low = std::max(h_low, eval(lower[s], x));
      if (upper_ok[s]) h_high = std::min(h_high, eval(upper[s], x));
    }
  }
};

/// Cells of the grid box covering [lo, hi] (inclusive), clipped to the grid.
struct Box {
  int i0, i1, j0, j1;
};
Box grid_box(const Model& model, Eigen::Vector2d lo, Eigen::Vector2d hi) {
  const double h = model.cell_size_m;
  const auto idx = [&](double v, double o) { return static_cast<int>(std::floor((v - o) / h)); };
  Box b{idx(lo.x(), model.grid_origin_m.x()), idx(hi.x(), model.grid_origin_m.x()) + 1,
        idx(lo.y(), model.grid_origin_m.y()), idx(hi.y(), model.grid_origin_m.y()) + 1};
  b.i0 = std::max(b.i0, 0);
  b.j0 = std::max(b.j0, 0);
  b.i1 = std::min(b.i1, model.grid_nx - 1);
  b.j1 = std::min(b.j1, model.grid_ny - 1);
  return b;
}

}  // namespace

/// [2.27] v_sub for one cell; continuous at f = h_low and f = h_high.
double swept_removal(double f, double h_low, double h_high) {
  if (f < h_low) return 0.0;
  if (f <= h_high) return f - h_low;
  return (h_high - h_low) + 0.5 * (f - h_high);  // the band + half of what rides above the blade
}

ToolResult tool_surface(const Model& model, State& state, const SpatulaInput& spatula, double dt_s,
                        std::vector<double>& delta) {
  const SpatulaConfig& sp = model.config.spatula;
  std::fill(delta.begin(), delta.end(), 0.0);
  ToolResult out;
  const bool had = state.spatula_had_pose;
  const Eigen::Vector3d prev = state.spatula_prev_position_m;
  const double prev_yaw = state.spatula_prev_yaw_rad;
  state.spatula_had_pose = spatula.active;
  state.spatula_prev_position_m = spatula.position_m;
  state.spatula_prev_yaw_rad = spatula.yaw_rad;
  if (!spatula.active || !had) return out;

  const Eigen::Vector2d w(std::cos(spatula.yaw_rad), std::sin(spatula.yaw_rad));
  const Eigen::Vector2d n(-w.y(), w.x());
  const Eigen::Vector2d velocity = (spatula.position_m - prev).head<2>() / dt_s;
  const double vn = velocity.dot(n);
  if (std::abs(vn) < sp.min_speed_m_s) return out;
  out.pushing = true;
  out.push_dir = vn > 0.0 ? n : Eigen::Vector2d(-n);

  // Contact vertices: the bottom and top edges at the previous and the current pose.
  const Eigen::Vector2d w_prev(std::cos(prev_yaw), std::sin(prev_yaw));
  const double half = 0.5 * sp.width_m;
  const Eigen::Vector2d c_now = spatula.position_m.head<2>(), c_prev = prev.head<2>();
  SweptHull hull;
  hull.q = {c_prev - half * w_prev, c_prev + half * w_prev, c_now + half * w, c_now - half * w};
  hull.z_low = {prev.z(), prev.z(), spatula.position_m.z(), spatula.position_m.z()};
  for (int k = 0; k < 4; ++k) hull.z_high[k] = hull.z_low[k] + sp.height_m;
  const double h = model.cell_size_m;
  if (!hull.build(1e-12 * h * h, 1e-12)) return out;
  hull.build_polygon();

  // [2.26]-[2.28]: interference and swept removal.
  Eigen::Vector2d lo = hull.q[0], hi = hull.q[0];
  for (const auto& p : hull.q) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  // A frame's sweep is often thinner than a cell, so each cell is sampled on a 4 x 4 sub-grid and
  // loses the mean of [2.27] over it: the swept fraction of the cell, with no cell skipped.
  constexpr int kSub = 4;
  const Eigen::Vector2d pad(0.5 * h, 0.5 * h);
  Box box = grid_box(model, lo - pad, hi + pad);
  double v_sub_total = 0.0;  // [2.28] V_sub, as a volume (Σ S v_sub)
  for (int j = box.j0; j <= box.j1; ++j) {
    for (int i = box.i0; i <= box.i1; ++i) {
      const int c = model.cell_at(i, j);
      if (c < 0) continue;
      const double f = state.height_m[c];
      double sum = 0.0;
      for (int sy = 0; sy < kSub; ++sy) {
        for (int sx = 0; sx < kSub; ++sx) {
          const Eigen::Vector2d x =
              model.position_m[c] + h * Eigen::Vector2d((sx + 0.5) / kSub - 0.5, (sy + 0.5) / kSub - 0.5);
          if (!hull.inside(x, 1e-15)) continue;
          double h_low = 0.0, h_high = 0.0;
          hull.heights(x, h_low, h_high);
          h_low = std::max(h_low, 0.0);
          if (!(h_low < f) || h_high < h_low) continue;  // (2): the lower intersection is below the surface
          sum += swept_removal(f, h_low, h_high);       // [2.27]
        }
      }
      if (!(sum > 0.0)) continue;
      const double v_sub = sum / (kSub * kSub);
      delta[c] -= v_sub;
      v_sub_total += model.area_m2[c] * v_sub;
      ++out.cells;
    }
  }
  out.removed_m3 = v_sub_total;
  if (!(v_sub_total > 0.0)) return out;

  // [2.29]-[2.31]: a quarter-elliptic cylinder ahead of the face, length c = d along the blade,
  // semi-axis a = T_3 |v . n| along the push direction and b = const up the face.
  // [2.29]; at least front_min (so the pile covers cells), at most the pan's radius (a hand
  // flick over one short frame must not spread the pile over the whole pan).
  const double a = std::clamp(sp.t3_s * std::abs(vn), sp.front_min_m, std::max(sp.front_min_m, model.config.pan.radius_m));
  const double b = sp.front_height_m;
  const Eigen::Vector2d p = out.push_dir;
  lo = c_now.cwiseMin(c_now + a * p) - half * w.cwiseAbs();
  hi = c_now.cwiseMax(c_now + a * p) + half * w.cwiseAbs();
  box = grid_box(model, lo, hi);
  double v_add_total = 0.0;  // [2.30] V_add (as a volume)
  const double inv_a = 1.0 / a;
  for (int pass = 0; pass < 2; ++pass) {
    // pass 0 measures V_add, pass 1 applies [2.31] G' = G + (V_sub / V_add) v_add (SPEC's fix of
    // the printed V_add / V_sub, so that the added volume equals the removed volume).
    const double scale = pass == 0 ? 0.0 : v_sub_total / v_add_total;
    for (int j = box.j0; j <= box.j1; ++j) {
      for (int i = box.i0; i <= box.i1; ++i) {
        const int c = model.cell_at(i, j);
        if (c < 0) continue;
        const Eigen::Vector2d r = model.position_m[c] - c_now;
        const double s = r.dot(p), t = r.dot(w);
        if (s < 0.0 || s > a || std::abs(t) > half) continue;
        const double v_add = b * std::sqrt(std::max(0.0, 1.0 - (s * inv_a) * (s * inv_a)));
        if (pass == 0)
          v_add_total += model.area_m2[c] * v_add;
        else
          delta[c] += scale * v_add;
      }
    }
    if (pass == 0 && !(v_add_total > 0.0)) break;
  }
  if (v_add_total > 0.0)
    out.added_m3 = v_sub_total;
  else
    out.spilled_m3 = v_sub_total;  // nothing of the pan ahead of the blade: boundary B, over the rim
  return out;
}

}  // namespace detail
}  // namespace np::food
