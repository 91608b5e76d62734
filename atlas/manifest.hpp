#pragma once
/// \file manifest.hpp
/// The atlas contract (format "noodlepan-atlas", version 1, DESIGN.md): atlas.json plus RGBA8
/// colour pages, RGB8 normal pages and 16-bit height pages. This header is the in-memory manifest
/// both the bake (writer) and the player (reader) use.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace np::atlas {

inline constexpr const char* kFormat = "noodlepan-atlas";
inline constexpr int kFormatVersion = 1;
inline constexpr int kMaxPagePx = 4096;  ///< pages are at most this many pixels on a side
inline constexpr int kMaxFrames = 1'000'000;  ///< readers reject manifests claiming more frames
inline constexpr int kMaxPages = 4096;        ///< readers reject manifests listing more pages
/// Readers reject an atlas.json larger than this before parsing it (parsing costs up to ~16x the
/// file in memory); bake render writes about 170 bytes a frame, so 64 MiB holds ~390,000 frames.
inline constexpr std::size_t kMaxManifestBytes = std::size_t{64} << 20;
/// Readers reject a loop.transitions list longer than this many entries per frame (bake render
/// keeps 2 per frame).
inline constexpr int kMaxTransitionsPerFrame = 16;
inline constexpr const char* kManifestFile = "atlas.json";  ///< the manifest's name in the atlas directory

/// One page: a grid of cols x rows frames, frames first_frame .. first_frame + cols*rows - 1
/// (the last page may be partly filled), stored row-major (frame k of the page at column
/// k % cols, row k / cols).
struct Page {
  std::string color;   ///< file name of the RGBA8 colour page, relative to the atlas directory
  std::string normal;  ///< file name of the RGB8 normal page (+z up)
  std::string height;  ///< file name of the 16-bit height page
  int first_frame = 0;
  int cols = 0;
  int rows = 0;
};

/// A jump the player may take from frame `from` to frame `to` (noodle states close), with its cost.
struct Transition {
  int from = 0;
  int to = 0;
  double cost = 0.0;
};

struct Manifest {
  std::string format = kFormat;
  int version = kFormatVersion;
  int frame_width_px = 0;
  int frame_height_px = 0;
  double extent_m = 0.0;      ///< side of the square a frame covers on the pan floor, m
  double height_scale_m = 0.0;///< metres per height-page unit (value 65535 = 65535 * scale)
  double fps = 0.0;
  int frame_count = 0;
  std::vector<Page> pages;
  /// [frame_count] where the noodles' centre of gravity lay on the pan, in pan uv (0..1 across
  /// extent_m, u along +x, v along -y); each frame image itself is centred on it (SPEC C3).
  std::vector<std::array<double, 2>> centroid_uv;
  std::string loop_mode = "pingpong";
  std::vector<Transition> transitions;
  std::string source_clip;    ///< file name of the clip it was rendered from
  std::string source_sha256;  ///< SHA-256 of that clip file
};

}  // namespace np::atlas
