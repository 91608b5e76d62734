#pragma once
/// \file atlas_texture.hpp
/// The baked noodle animation on the GPU: every frame of every page uploaded once, at start-up,
/// into two 2-D texture arrays (layer = frame): colour RGBA8 (straight alpha = coverage) and the
/// relief RG16: the height page (R) and its mean over about a centimetre (G), the local pile top
/// the view's parallax mapping measures depth from. Normal pages are not uploaded: the baked colour already carries the strands' shading,
/// and the view relights it from the heightfield's own normals. Sampling outside a frame returns transparent (clamp to a
/// zero border); `mirrored_sampler` reads the same textures mirrored instead, for lookups that
/// must always find strands.

#include "atlas/manifest_images.hpp"

namespace np::view {

class AtlasTexture {
 public:
  /// Uploads `atlas`. Throws np::UserError (exit 2) when it has more frames than the GL allows
  /// in a texture array, or frames larger than the GL's texture size limit.
  explicit AtlasTexture(const atlas::LoadedAtlas& atlas);
  ~AtlasTexture();
  AtlasTexture(const AtlasTexture&) = delete;
  AtlasTexture& operator=(const AtlasTexture&) = delete;

  unsigned color() const { return color_; }
  /// The relief array: R = height page, G = its local mean (normalised 16-bit).
  unsigned height() const { return height_; }
  /// A sampler object that repeats frames mirrored (bind it to a unit with color()).
  unsigned mirrored_sampler() const { return mirrored_; }
  /// Metres per unit of a sampled (normalised) height: 65535 x the manifest's height_scale_m.
  double height_unit_m() const { return height_unit_m_; }
  int frame_count() const { return frame_count_; }
  /// Side of the square a frame covers on the pan floor, m.
  double extent_m() const { return extent_m_; }
  /// Bytes uploaded (for the start-up log).
  std::size_t bytes() const { return bytes_; }

 private:
  unsigned color_ = 0;
  unsigned height_ = 0;
  unsigned mirrored_ = 0;
  int frame_count_ = 0;
  double height_unit_m_ = 0.0;
  double extent_m_ = 0.0;
  std::size_t bytes_ = 0;
};

}  // namespace np::view
