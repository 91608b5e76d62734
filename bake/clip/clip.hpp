#pragma once
/// \file clip.hpp
/// A simulated clip in memory: exactly the datasets of clip.h5 (format "noodlepan-clip",
/// version 2, docs/clip-format.md; version 1 files, which have no pan pose, still read). The simulator fills it frame by frame; the renderer reads it.
/// Positions are stored as float32 like the file; the exact float64 state lives in the checkpoint.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace np::clip {

inline constexpr const char* kFormat = "noodlepan-clip";
inline constexpr int kFormatVersion = 2;
inline constexpr int kOldestFormatVersion = 1;  ///< readers accept versions 1 .. kFormatVersion

/// Per-frame statistics (/frames/stats/*), one entry per frame.
struct FrameStats {
  std::vector<std::int32_t> contacts;           ///< [F] contact pairs resolved in the frame's last step
  std::vector<double> kinetic_energy;           ///< [F] J
  std::vector<float> max_strain;                ///< [F] max |l - l0| / l0 over all segments
  std::vector<std::int32_t> interpenetrations;  ///< [F] non-neighbour segment pairs closer than D/2
};

/// One clip: topology plus F frames of P masses and T tools.
struct Clip {
  // ---- root attributes
  std::string generator;   ///< e.g. "bake 0.1.0"
  std::string scene_yaml;  ///< the full scene text the clip was baked from
  std::uint64_t seed = 0;  ///< scene.seed

  // ---- scene facts the renderer and player need (also recoverable from scene_yaml)
  double pan_radius_m = 0.0;     ///< /pan attrs: radius of the pan floor, m
  double wall_height_m = 0.0;    ///< /pan attrs: side wall height, m
  double fps = 0.0;              ///< frames per second of the recording
  double tool_radius_m = 0.0;    ///< radius of the (first) tool, m; 0 if none

  // ---- /topology
  std::vector<std::int32_t> strand_offsets;  ///< [S+1] noodle s owns masses [off[s], off[s+1])
  std::vector<float> diameter_m;             ///< [S] m

  // ---- /frames
  std::vector<double> time_s;     ///< [F] s
  std::vector<float> positions;   ///< [F x P x 3] m, frame-major, then mass, then xyz
  std::vector<float> tools;       ///< [F x T x 3] m, tool axis foot point (x, y, z of its bottom)
  std::vector<float> centroid;    ///< [F x 3] m, centre of gravity of all masses
  /// [F x 7] the pan's pose per frame, pan frame -> world: translation x, y, z (m), then the
  /// rotation as a unit quaternion w, x, y, z. Empty for a version-1 clip (the pan at rest at
  /// the origin).
  std::vector<double> pan_pose;
  FrameStats stats;

  int strand_count() const { return strand_offsets.empty() ? 0 : static_cast<int>(strand_offsets.size()) - 1; }
  int mass_count() const { return strand_offsets.empty() ? 0 : strand_offsets.back(); }
  int frame_count() const { return static_cast<int>(time_s.size()); }
  int tool_count() const {
    const std::size_t f = time_s.size();
    return f == 0 ? 0 : static_cast<int>(tools.size() / (f * 3));
  }
  /// Frame f's [P x 3] positions in the pan's frame (as they lie in the pan), into `out`
  /// (P * 3 floats). Without a pan pose, the stored positions.
  void pan_frame_positions(int f, float* out) const;
  /// Frame f's centroid in the pan's frame.
  std::array<double, 3> pan_frame_centroid(int f) const;
  /// Rewrites positions, tools and centroids into the pan's frame and drops the pose: the clip
  /// then reads as if its pan had stood still (what the renderer draws).
  void to_pan_frame();
  /// Pointer to frame f's [P x 3] positions.
  const float* frame_positions(int f) const {
    return positions.data() + static_cast<std::size_t>(f) * static_cast<std::size_t>(mass_count()) * 3;
  }
};

}  // namespace np::clip
