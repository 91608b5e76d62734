#pragma once
/// \file frame_view.hpp
/// The top-down orthographic camera of one atlas frame (SPEC C3): a square of `extent_m` on the
/// pan floor, centred on the noodles' centre of gravity, sampled by size_px x size_px pixels.
///
/// Image axes: column i grows along +x, row j grows along -y (image up = +y on the pan floor).
/// Pan uv: u = 0.5 + x / extent_m, v = 0.5 - y / extent_m, so the pan centre (origin) is (0.5, 0.5)
/// and uv spans the pan diameter when extent_m = 2 * pan radius.

#include <array>

namespace np::render {

struct FrameView {
  int size_px = 0;          ///< samples per side (frame pixels x supersample)
  double extent_m = 0.0;    ///< side of the square on the pan floor, m
  double center_x_m = 0.0;  ///< world x at the frame centre, m (the frame's centroid)
  double center_y_m = 0.0;  ///< world y at the frame centre, m

  /// Metres per sample.
  double sample_m() const { return extent_m / size_px; }
  /// World x of column i's sample centre.
  double x_of(int i) const { return center_x_m + ((i + 0.5) / size_px - 0.5) * extent_m; }
  /// World y of row j's sample centre.
  double y_of(int j) const { return center_y_m - ((j + 0.5) / size_px - 0.5) * extent_m; }
  /// Continuous column coordinate of world x (sample i covers [i, i+1)).
  double col_of(double x) const { return (x - center_x_m) / extent_m * size_px + 0.5 * size_px; }
  /// Continuous row coordinate of world y.
  double row_of(double y) const { return (center_y_m - y) / extent_m * size_px + 0.5 * size_px; }
};

/// Pan uv of a world point on the floor (see the file comment).
inline std::array<double, 2> pan_uv(double x_m, double y_m, double extent_m) {
  return {0.5 + x_m / extent_m, 0.5 - y_m / extent_m};
}

}  // namespace np::render
