#pragma once
/// \file clip_io.hpp
/// clip.h5 on disk (format "noodlepan-clip", version 1; docs/clip-format.md is the byte-level
/// description). Three entry points:
///  * `read_clip` loads a whole clip and checks it (the renderer and `bake info` call it);
///  * `ClipWriter` streams a clip frame by frame while a bake runs, with checkpoints a killed bake
///    resumes from (`bake simulate` uses it);
///  * `write_clip` writes an in-memory `Clip` in one go (tests, tools).
/// All of them speak HDF5 through the C API only here; HDF5's own error printing is switched off
/// and every failure becomes one `np::UserError` line naming the file and the dataset.

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "bake/clip/clip.hpp"

namespace np::clip {

/// Reads and checks `path`. Throws `np::UserError` with exit code 2 (bad input) when the file is
/// missing, not HDF5, truncated, of a foreign format or version, not finished (a `.partial` a bake
/// left behind), or when its datasets' shapes disagree with each other; the message names the file
/// and the dataset and says what to do.
Clip read_clip(const std::string& path);

/// The scene text of the finished clip at `path`, with read_clip's checks of the file and its
/// root attributes but without reading a frame (what `bake set` compares to decide a rebake).
std::string read_clip_scene(const std::string& path);

/// Writes `clip` to `path` (replacing it) exactly as a bake would, including the
/// `/frames/by_index` views, and marks it complete. Throws `np::UserError` (exit 3) on I/O failure.
void write_clip(const Clip& clip, const std::string& path);

/// What a clip file states before its first frame: root attributes, pan facts and topology.
struct ClipHeader {
  std::string generator;                     ///< e.g. "bake 0.1.0"
  std::string scene_yaml;                    ///< the full scene text
  std::uint64_t seed = 0;                    ///< scene.seed
  double pan_radius_m = 0.0;                 ///< pan floor radius, m
  double wall_height_m = 0.0;                ///< pan wall height, m
  double fps = 0.0;                          ///< frames per second
  double tool_radius_m = 0.0;                ///< first tool's radius, m (0 without tools)
  std::vector<std::int32_t> strand_offsets;  ///< [S+1]
  std::vector<float> diameter_m;             ///< [S] m
  int tool_count = 0;                        ///< T

  int mass_count() const { return strand_offsets.empty() ? 0 : strand_offsets.back(); }
};

/// One recorded frame, as `ClipWriter::append` takes it. Spans must hold P*3 and T*3 floats.
struct FrameRecord {
  double time_s = 0.0;
  std::span<const float> positions;   ///< [P x 3] m
  std::span<const float> tools;       ///< [T x 3] m
  std::array<float, 3> centroid{};    ///< m
  std::array<double, 7> pan_pose{0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0};  ///< x y z m, quaternion w x y z
  std::int32_t contacts = 0;
  double kinetic_energy = 0.0;        ///< J
  float max_strain = 0.0f;
  std::int32_t interpenetrations = 0;
};

/// One exact state field of a checkpoint (the simulator's `for_each_field` names and values).
/// Exactly one of `f64` / `u64` is used. `columns` is 3 for [n x 3] arrays (positions,
/// velocities), 1 for flat ones; it only shapes the dataset for people reading the file.
struct CheckpointField {
  std::string name;
  std::vector<double> f64;
  std::vector<std::uint64_t> u64;
  int columns = 1;
};

/// A resumable point of a bake: the exact state after `frame_count` recorded frames.
struct Checkpoint {
  std::int64_t frame_count = 0;        ///< frames recorded when the state was taken
  std::vector<CheckpointField> fields; ///< in the simulator's field order

  const CheckpointField* find(const std::string& name) const;
};

/// What an unfinished clip (a bake's `.partial`) holds: its header and its last checkpoint.
struct PartialClip {
  ClipHeader header;
  Checkpoint checkpoint;  ///< frame_count frames before it are in the file
};

/// Reads an unfinished clip without changing it. Throws `np::UserError` exit 2 if the file is not
/// an unfinished clip, has no complete checkpoint or holds fewer frames than its checkpoint.
PartialClip read_partial_clip(const std::filesystem::path& path);

/// Streams a clip to disk: create (or reopen to resume), append frames, checkpoint, finalize.
/// Frames are appended to extendible datasets and flushed at every checkpoint, so a killed bake
/// loses at most the frames since its last checkpoint. Not thread-safe; one writer per file.
/// Every failure throws `np::UserError`: exit 3 for I/O, exit 2 for a file that cannot be resumed.
class ClipWriter {
 public:
  /// Creates `path` (replacing any file there, and removing a `<path>.resume` copy an
  /// interrupted resume left) with `header`'s attributes and topology and no frames. The root
  /// attribute `complete` stays 0 until `finalize`.
  static ClipWriter create(const std::filesystem::path& path, const ClipHeader& header);
  /// Continues an unfinished clip for `--resume` from its last checkpoint. The frames up to that
  /// checkpoint are written again, into a new file that then replaces `path`, with a checkpoint
  /// after every frame count for which `checkpoint_after` is true, exactly as the uninterrupted
  /// bake wrote them: HDF5 forgets its free space when a file closes, so appending to the
  /// reopened file would lay out different bytes than a bake that never stopped. Frames after
  /// the checkpoint are dropped. Throws exit 2 if the file is not an unfinished clip or has no
  /// checkpoint, exit 3 if the new file cannot be written (`path` is then left as it was).
  static ClipWriter resume(const std::filesystem::path& path,
                           const std::function<bool(std::int64_t frames)>& checkpoint_after);

  ClipWriter(ClipWriter&&) noexcept;
  ClipWriter& operator=(ClipWriter&&) noexcept;
  ~ClipWriter();

  const ClipHeader& header() const;
  /// Frames in the file now.
  std::int64_t frame_count() const;
  /// The checkpoint `resume` found (nullopt for a freshly created file).
  const std::optional<Checkpoint>& resumed_checkpoint() const;

  /// Appends one frame to every /frames dataset.
  void append(const FrameRecord& frame);
  /// Replaces /checkpoint with `checkpoint` (whose frame_count must equal frame_count()) and
  /// flushes the file, so everything up to here survives a crash.
  void write_checkpoint(const Checkpoint& checkpoint);
  /// Writes /frames/by_index, sets `complete` = 1, flushes and closes the file.
  void finalize();
  /// Flushes and closes without finalizing (the file stays resumable). Safe to call twice.
  void close();

  struct Impl;  ///< the open file (clip_writer.cpp)

 private:
  explicit ClipWriter(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

/// M if every strand of `offsets` has M masses, else 0.
int uniform_strand_masses(const std::vector<std::int32_t>& offsets);
/// /topology/connectivity's values: mass indices strand by strand (uniform strands), or XDMF Mixed
/// records `2, n, i0 .. i(n-1)` per strand when strands differ in length.
std::vector<std::int32_t> polyline_connectivity(const std::vector<std::int32_t>& offsets);

/// Writes the XDMF 3 sidecar for a finished clip of `header`'s topology and `frame_count` frames
/// to `xmf_path`; its HDF5 references name `h5_file_name` relative to the sidecar's directory.
/// Throws `np::UserError` (exit 3) if it cannot be written.
void write_xdmf(const std::filesystem::path& xmf_path, const std::string& h5_file_name, const ClipHeader& header,
                const std::vector<double>& time_s);

}  // namespace np::clip
