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

/// The most bytes all pages of one atlas may decode to (9 bytes a pixel: RGBA8 + RGB8 + 16-bit
/// height), about seven pages of 4096 x 4096 px: checked from the manifest before any decoding.
inline constexpr std::uint64_t kMaxDecodedBytes = std::uint64_t{1} << 30;

/// Bytes the pages of `m` decode to (what kMaxDecodedBytes bounds).
std::uint64_t decoded_bytes(const Manifest& m);

/// Reads the manifest (`read_manifest`), checks the decoded size of all pages against
/// kMaxDecodedBytes, then every page's PNG header (signature, size, bit depth and colour type
/// against the manifest, read from the IHDR chunk without decoding), and only then decodes the
/// pages. Throws `np::UserError` with a one-line message on any problem: exit 2 for a bad atlas,
/// exit 3 for a page that exists but cannot be read. Neither OpenCV nor libpng prints anything.
LoadedAtlas load_atlas(const std::filesystem::path& dir);

/// Copies frame `frame` out of its page (0 <= frame < frame_count).
LayerImages copy_frame(const LoadedAtlas& atlas, int frame);

}  // namespace np::atlas
