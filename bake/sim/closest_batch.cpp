// closest_params_batch: the closest points of many segment pairs at once, four to a vector.
// The scalar closest_params is a chain of dependent divisions and branches (half of a pile's
// pairs clamp an end), so one pair at a time leaves the processor waiting; four lanes of the
// same operations in the same order give the same bits (IEEE arithmetic per lane, no fused
// multiply-add: the project builds with -ffp-contract=off) and keep the divider busy. On x86-64
// the function is also compiled for AVX2 and picked at load time; the SSE2 default runs the
// four lanes as two halves.
#include <cstring>

#include "bake/sim/lanes.hpp"
#include "bake/sim/segment_distance.hpp"

namespace np::sim {
using lanes::M4;
using lanes::V4;

NP_LANES_CLONES
void closest_params_batch(ClosestBatch& batch) {
  const int n = batch.n;
  const V4 zero = {0.0, 0.0, 0.0, 0.0};
  const V4 one = {1.0, 1.0, 1.0, 1.0};
  const V4 tiny = {1e-20, 1e-20, 1e-20, 1e-20};
  for (int k = 0; k < n; k += 4) {
    // Lanes past the end repeat the last problem (their results are never read).
    const double* pa[4];
    const double* pb[4];
    for (int l = 0; l < 4; ++l) {
      const int j = k + l < n ? k + l : n - 1;
      pa[l] = batch.a[j];
      pb[l] = batch.b[j];
    }
#define NP_LANES(p, o) V4{p[0][o], p[1][o], p[2][o], p[3][o]}
    const V4 p0x = NP_LANES(pa, 0), p0y = NP_LANES(pa, 1), p0z = NP_LANES(pa, 2);
    const V4 p1x = NP_LANES(pa, 3), p1y = NP_LANES(pa, 4), p1z = NP_LANES(pa, 5);
    const V4 q0x = NP_LANES(pb, 0), q0y = NP_LANES(pb, 1), q0z = NP_LANES(pb, 2);
    const V4 q1x = NP_LANES(pb, 3), q1y = NP_LANES(pb, 4), q1z = NP_LANES(pb, 5);
#undef NP_LANES
    // closest_params, line by line; its branches become selects.
    const V4 d1x = p1x - p0x, d1y = p1y - p0y, d1z = p1z - p0z;
    const V4 d2x = q1x - q0x, d2y = q1y - q0y, d2z = q1z - q0z;
    const V4 rx = p0x - q0x, ry = p0y - q0y, rz = p0z - q0z;
    const V4 a = d1x * d1x + d1y * d1y + d1z * d1z;
    const V4 e = d2x * d2x + d2y * d2y + d2z * d2z;
    const V4 f = d2x * rx + d2y * ry + d2z * rz;
    const V4 c = d1x * rx + d1y * ry + d1z * rz;
    const V4 b = d1x * d2x + d1y * d2y + d1z * d2z;
    const V4 denom = a * e - b * b;
    // std::clamp(v, 0, 1): v < 0 ? 0 : (1 < v ? 1 : v), NaN passing through.
#define NP_CLAMP01(v) ((v) < zero ? zero : (one < (v) ? one : (v)))
    const V4 line = (b * f - c * e) / denom;
    const V4 s0 = denom > tiny * a * e ? NP_CLAMP01(line) : zero;
    const V4 t0 = (b * s0 + f) / e;
    const V4 s_lo = -c / a;
    const V4 s_hi = (b - c) / a;
    const V4 s = t0 < zero ? NP_CLAMP01(s_lo) : (t0 > one ? NP_CLAMP01(s_hi) : s0);
    const V4 t = t0 < zero ? zero : (t0 > one ? one : t0);
#undef NP_CLAMP01
    const V4 dx = (p0x + s * d1x) - (q0x + t * d2x);
    const V4 dy = (p0y + s * d1y) - (q0y + t * d2y);
    const V4 dz = (p0z + s * d1z) - (q0z + t * d2z);
    const V4 d2 = dx * dx + dy * dy + dz * dz;
    std::memcpy(&batch.s[k], &s, sizeof s);
    std::memcpy(&batch.t[k], &t, sizeof t);
    std::memcpy(&batch.d2[k], &d2, sizeof d2);
    std::memcpy(&batch.delta[0][k], &dx, sizeof dx);
    std::memcpy(&batch.delta[1][k], &dy, sizeof dy);
    std::memcpy(&batch.delta[2][k], &dz, sizeof dz);
    // A point-like segment takes closest_params' own branches (rare: zero-length segments).
    const M4 degenerate = (a <= tiny) | (e <= tiny);
    for (int l = 0; l < 4 && k + l < n; ++l) {
      if (degenerate[l] == 0) continue;
      double delta[3];
      const int j = k + l;
      batch.d2[j] = closest_params(pa[l], pa[l] + 3, pb[l], pb[l] + 3, batch.s[j], batch.t[j], delta);
      for (int q = 0; q < 3; ++q) batch.delta[q][j] = delta[q];
    }
  }
}

}  // namespace np::sim
