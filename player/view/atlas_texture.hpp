#pragma once
/// \file atlas_texture.hpp
/// The baked noodle animation on the GPU: every frame of every page uploaded once, at start-up,
/// into two 2-D texture arrays (layer = frame): colour RGBA8 (straight alpha = coverage) and the
/// normal map RGB8 (+z up). Height pages are not uploaded: the heightfield model supplies the
/// geometry. Sampling outside a frame returns transparent (clamp to a zero border).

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
  unsigned normal() const { return normal_; }
  int frame_count() const { return frame_count_; }
  /// Side of the square a frame covers on the pan floor, m.
  double extent_m() const { return extent_m_; }
  /// Bytes uploaded (for the start-up log).
  std::size_t bytes() const { return bytes_; }

 private:
  unsigned color_ = 0;
  unsigned normal_ = 0;
  int frame_count_ = 0;
  double extent_m_ = 0.0;
  std::size_t bytes_ = 0;
};

}  // namespace np::view
