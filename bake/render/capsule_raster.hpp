#pragma once
/// \file capsule_raster.hpp
/// Ray-casts noodle segments, drawn as capsules of the noodle's diameter (SPEC A1), straight down
/// onto a grid of samples, keeping the top-most surface per sample (a per-sample depth test, so
/// noodles that cross are drawn over and under each other correctly). Each sample keeps the
/// surface height, the exact surface normal, the strand's tangent (the segment's direction, for
/// anisotropic highlights) and the strand it belongs to. Pure: no I/O, no allocation once the
/// buffers are sized.

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include "bake/render/frame_view.hpp"

namespace np::render {

/// `top_z` of a sample no capsule covers.
inline constexpr float kEmptyZ = -std::numeric_limits<float>::infinity();

/// Per-sample results of rasterising one frame, each [size x size], row-major.
struct SampleBuffers {
  int size = 0;
  std::vector<float> top_z;            ///< m, height of the top-most surface; kEmptyZ if uncovered
  std::vector<float> nx, ny, nz;       ///< unit surface normal at that surface (world axes)
  std::vector<float> tx, ty, tz;       ///< unit tangent of that surface's segment; 0 for a lone sphere
  std::vector<std::int32_t> strand;    ///< strand index of that surface; -1 if uncovered

  /// Sizes every buffer for size x size samples (allocates only when growing).
  void resize(int size_px);
  /// Marks every sample uncovered.
  void clear();
};

using Vec3 = std::array<double, 3>;

/// The top surface of the capsule {p : dist(p, segment p0-p1) <= r} on the vertical line through
/// (x, y): returns false if the line misses it, else sets `z` to the highest point and `n` to the
/// outward unit normal there (the direction from the nearest axis point).
bool capsule_top(double x, double y, const Vec3& p0, const Vec3& p1, double r, double& z, Vec3& n);

/// Draws one capsule into `buf` (sized for `view.size_px`), overwriting a sample only where the
/// capsule's top lies above what is there. The samples it wins get p0 -> p1 as their tangent.
void draw_capsule(const FrameView& view, const Vec3& p0, const Vec3& p1, double r, std::int32_t strand,
                  SampleBuffers& buf);

}  // namespace np::render
