#pragma once
/// \file manifest_images.hpp
/// Loads a whole atlas (manifest + page pixels) into plain buffers, with no OpenCV type in the
/// interface (target np_atlas_images, which links OpenCV imgcodecs privately). This is what the
/// player uploads as its video texture.
///
/// Pixel layouts (row-major, top row first, no padding):
///   colour  RGBA8, straight alpha (alpha = coverage), sRGB-encoded colour
///   normal  RGB8, n = (rgb / 255) * 2 - 1, +z up, x along the frame's +u, y along the frame's -v
///           (i.e. image up is +y on the pan floor)
///   height  uint16, pile height above the floor = value * Manifest::height_scale_m metres

#include <cstdint>
#include <filesystem>
#include <vector>

#include "atlas/manifest.hpp"
#include "atlas/manifest_io.hpp"

namespace np::atlas {

/// The three layers of one page (or of one frame, see `copy_frame`).
struct LayerImages {
  int width_px = 0;
  int height_px = 0;
  std::vector<std::uint8_t> color;    ///< [height_px x width_px x 4] RGBA8
  std::vector<std::uint8_t> normal;   ///< [height_px x width_px x 3] RGB8
  std::vector<std::uint16_t> height;  ///< [height_px x width_px] height units
};

/// A loaded atlas: its directory, manifest and every page's pixels (pages[i] <-> manifest.pages[i]).
struct LoadedAtlas {
  std::filesystem::path dir;
  Manifest manifest;
  std::vector<LayerImages> pages;
};

/// Reads the manifest (`read_manifest`) and decodes every page, checking each page image's size
/// (cols * frame width by rows * frame height), channel count and bit depth against the
/// manifest. Throws `np::UserError` (exit 2) with a one-line message on any problem.
LoadedAtlas load_atlas(const std::filesystem::path& dir);

/// Copies frame `frame` out of its page (0 <= frame < frame_count).
LayerImages copy_frame(const LoadedAtlas& atlas, int frame);

}  // namespace np::atlas
