#pragma once
/// \file frame_renderer.hpp
/// Renders one clip frame into its three atlas layers (colour RGBA8, normal RGB8, height 16-bit):
///
///   1. rasterise every segment as a capsule into supersampled buffers (capsule_raster.hpp),
///   2. occlusion (pile_occlusion.hpp): how far each sample lies under the local pile top at a
///      near and a wide scale (burial), and whether the light reaches it (cast shadows),
///   3. shade each covered sample in linear light (strand_shading.hpp): per-strand albedo x
///      (sky ambient x burial + Lambert x shadow) + a white anisotropic (Kajiya-Kay) highlight
///      along the strand, orthographic view from +z,
///   4. resolve ss x ss samples into one pixel: alpha = coverage, straight (un-premultiplied)
///      sRGB colour, renormalised mean normal, and the mean height of the covered samples
///      (straight like the colour: a strand's edge pixel keeps the strand's height).
///
/// The renderer is configured once (`FrameRenderer`, immutable, shared by threads); each thread
/// owns one `RenderScratch`. Output is bit-identical whatever the thread count.

#include <array>
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "bake/render/capsule_raster.hpp"
#include "bake/render/frame_view.hpp"
#include "bake/render/strand_shading.hpp"
#include "bake/scene/render_settings.hpp"

namespace np::render {

/// The three layers one frame is written into (usually ROIs of atlas pages), each
/// frame_size x frame_size. OpenCV channel order: colour BGRA (CV_8UC4), normal BGR (CV_8UC3)
/// holding (n_z, n_y, n_x) mapped from [-1, 1] to [0, 255], height CV_16UC1.
struct FrameTarget {
  cv::Mat color;
  cv::Mat normal;
  cv::Mat height;
};

/// Per-thread working memory of `FrameRenderer::render`.
struct RenderScratch {
  SampleBuffers samples;  ///< supersampled rasteriser output
  cv::Mat height_ss;      ///< CV_32F, supersampled height above the floor (0 where empty), m
  cv::Mat near_ss;        ///< CV_32F, pile top at the near scale (burial), m
  cv::Mat wide_ss;        ///< CV_32F, pile top at the wide scale (burial), m
  cv::Mat sun_ss;         ///< CV_32F, visibility of the light, 0..1
  cv::Mat tmp_ss;         ///< CV_32F, filter temporary
  std::vector<float> rgb; ///< [3 x size^2] shaded linear colour per sample
};

/// What a FrameRenderer needs to know about the noodles: the clip's topology.
struct StrandTopology {
  std::vector<std::int32_t> strand_offsets;  ///< [S+1] noodle s owns masses [off[s], off[s+1])
  std::vector<float> diameter_m;             ///< [S] m
};

class FrameRenderer {
 public:
  /// `frame_size_px` and `supersample` come from the CLI or `settings`; `extent_m` is the side
  /// of the square a frame covers (frame_extent_for); `height_scale_m` metres per height unit
  /// (see atlas/manifest.hpp).
  FrameRenderer(const bake::RenderSettings& settings, StrandTopology topology, int frame_size_px, int supersample,
                double extent_m, double height_scale_m);

  int frame_size_px() const { return frame_size_px_; }
  int supersample() const { return supersample_; }
  double extent_m() const { return extent_m_; }
  /// Linear albedo of strand s (base colour with its deterministic variation).
  const std::array<double, 3>& strand_albedo(int s) const { return albedo_[static_cast<std::size_t>(s)]; }

  /// Sizes `scratch` for this renderer (call once per thread; render() also does it lazily).
  void prepare(RenderScratch& scratch) const;

  /// Rasterises, shades and resolves one frame whose positions are `positions` [P x 3] (m) with
  /// the frame centred on (center_x_m, center_y_m), into `target` (already allocated).
  void render(const float* positions, double center_x_m, double center_y_m, RenderScratch& scratch,
              const FrameTarget& target) const;

  /// Steps 1-3 only: leaves samples and shaded colour in `scratch` (tests inspect them).
  void rasterize_and_shade(const float* positions, double center_x_m, double center_y_m,
                           RenderScratch& scratch) const;

 private:
  void occlusion(RenderScratch& scratch) const;
  void shade(RenderScratch& scratch) const;
  void resolve(RenderScratch& scratch, const FrameTarget& target) const;

  bake::RenderSettings settings_;
  StrandTopology topology_;
  int frame_size_px_;
  int supersample_;
  double extent_m_;
  double height_scale_m_;
  double mean_diameter_m_ = 0.0;
  std::vector<std::array<double, 3>> albedo_;  ///< [S] linear rgb
  StrandShader shader_;
  std::vector<std::uint8_t> srgb_lut_;         ///< [kLutSize] linear -> sRGB 8-bit
};

/// Deterministic per-strand variation in [-1, 1] (two independent values per strand).
std::array<double, 2> strand_jitter(int strand);

}  // namespace np::render
