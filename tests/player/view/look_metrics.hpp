#pragma once
/// \file look_metrics.hpp
/// Numbers about what a frame shows, read from a frame the renderer drew in mask mode
/// (Renderer::set_mask_mode): red = inside the food's outline, blue = food drawn, green = the
/// share of that pixel's colour that comes from strands. Used by the view tests and bench_look.

#include <cstdint>
#include <vector>

namespace np::test {

struct MaskStats {
  int food_px = 0;            ///< pixels where food is drawn (blue >= 128)
  double strand_share = 0.0;  ///< mean strand share (green / 255) over those pixels, 0..1
  int textured_px = 0;        ///< food pixels at least half of whose colour comes from strands
  int base_only_px = 0;       ///< food pixels with under 5 % of their colour from strands
  int outline_px = 0;         ///< pixels inside the outline (red >= 128)
};

/// Counts over an RGBA8 frame of `width` x `height` (rows bottom-up or top-down: either).
MaskStats measure_mask(const std::vector<std::uint8_t>& rgba, int width, int height);

/// The sharpest inward turn of the food's outline (the red mask's largest region), in degrees:
/// at each outline pixel, the angle between the chords of `chord_px` pixels before and after it,
/// counted where the outline turns against its overall sense (a dent). A smooth convex outline
/// has none beyond the pixels' own steps (~15 degrees); a staircase of grid cells has a dent of
/// about 90 at every inner corner. `at_x`, `at_y` (optional) receive where it is.
double outline_max_dent_deg(const std::vector<std::uint8_t>& rgba, int width, int height, int chord_px,
                            int* at_x = nullptr, int* at_y = nullptr);

}  // namespace np::test
