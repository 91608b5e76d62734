#pragma once
/// \file tiny_atlas.hpp
/// A small, valid noodlepan atlas written by the tests themselves (OpenCV pages + the project's
/// manifest writer), so player tests run without a baked atlas. Frame k shows cream noodle
/// strands turned by k * 360/frame_count degrees on a transparent background, so both the
/// strands' colour and the frame index are visible in rendered pixels.

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "atlas/set_manifest.hpp"

namespace np::test {

struct TinyAtlasSpec {
  int frame_count = 12;
  int frame_px = 64;       ///< frames are square
  int cols = 4;            ///< frames per page row
  int rows = 2;            ///< frame rows per page (so 12 frames = 2 pages)
  double extent_m = 0.30;  ///< side of the floor square a frame covers
  double fps = 28.0;
  int strands = 7;         ///< parallel strands across the frame, frame_px / (strands + 2) apart
  int strand_px = 3;       ///< drawn width of a strand
  double length = 0.9;     ///< strand length as a fraction of the frame side
  std::array<int, 3> strand_bgr{180, 238, 245};  ///< strand colour (cream)
};

/// One clip of a tiny set: its name, atlas and motion descriptor.
struct TinySetClip {
  std::string name;
  TinyAtlasSpec atlas;
  atlas::MotionDescriptor motion;
};

/// Writes a clip set into `dir`: each clip's tiny atlas under dir/NAME/atlas and set.json
/// (atlas/set_manifest.hpp) listing them and `transitions`. Returns `dir`.
std::filesystem::path write_tiny_set(const std::filesystem::path& dir, const std::vector<TinySetClip>& clips,
                                     const std::vector<atlas::SetTransition>& transitions);

/// Writes the atlas into `dir` (created) and returns `dir`.
std::filesystem::path write_tiny_atlas(const std::filesystem::path& dir, const TinyAtlasSpec& spec = {});

}  // namespace np::test
