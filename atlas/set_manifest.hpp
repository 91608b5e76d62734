#pragma once
/// \file set_manifest.hpp
/// The clip-set contract (format "noodlepan-set", version 1; docs/set-format.md): a directory
/// holding set.json and one atlas per clip. `bake set` writes it; the player reads it and picks
/// the clip whose motion descriptor matches what the visitor does.
///
/// set.json:
///
///     {"format": "noodlepan-set", "version": 1, "name": "default",
///      "clips": [{"name": "rest", "atlas": "rest/atlas", "clip": "rest/clip.h5",
///                 "frame_count": 56, "fps": 28.0,
///                 "motion": {"kind": "rest", "axis": "none", "sense": "none",
///                            "frequency_hz": 0.0, "amplitude_m": 0.0}}, ...],
///      "transitions": [[from_clip, from_frame, to_clip, to_frame, cost], ...]}
///
/// Frames are atlas frame indices of the clips' atlases; costs are in noodle diameters, the
/// in-clip transition cost of docs/atlas-format.md measured across two clips of one portion
/// (same strands), positions taken in the pan's frame.

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "atlas/diagnostics.hpp"

namespace np::atlas {

inline constexpr const char* kSetFormat = "noodlepan-set";
inline constexpr int kSetFormatVersion = 1;
inline constexpr const char* kSetManifestFile = "set.json";
/// Readers reject sets with more clips. A sweep of seeds or parameters may be this large; the
/// player, which keeps every atlas on the GPU, plays at most kMaxPlayerClips of them.
inline constexpr int kMaxSetClips = 1024;
inline constexpr int kMaxPlayerClips = 64;
inline constexpr int kMaxSetTransitions = 1'000'000;      ///< readers reject longer transition lists
/// Readers reject a larger set.json before parsing it: bake set writes about 60 bytes a
/// transition, so 80 MiB holds kMaxSetTransitions of them.
inline constexpr std::size_t kMaxSetManifestBytes = std::size_t{80} << 20;

/// What the visitor does that a clip shows.
enum class MotionKind { kRest, kSwing, kCircle, kJerk };
/// The pan axis a swing or jerk runs along: x = left-right, y = forward-back (away from the
/// visitor), pan frame as in SPEC B (+x right, +y away).
enum class MotionAxis { kNone, kX, kY };
/// Which way a circle turns, seen from above: counter-clockwise or clockwise.
enum class MotionSense { kNone, kCcw, kCw };

/// A clip's motion descriptor: the player matches recognised input against it.
struct MotionDescriptor {
  MotionKind kind = MotionKind::kRest;
  MotionAxis axis = MotionAxis::kNone;    ///< swing, jerk: the axis; else kNone
  MotionSense sense = MotionSense::kNone; ///< circle: the sense; else kNone
  double frequency_hz = 0.0;              ///< swing, circle: cycles per second; else 0
  double amplitude_m = 0.0;               ///< swing, circle, jerk: peak pan displacement, m
};

struct SetClip {
  std::string name;   ///< unique in the set: [a-z0-9_-]+
  std::string atlas;  ///< atlas directory, relative to the set directory (stays inside it)
  std::string clip;   ///< clip.h5 it was rendered from, relative to the set directory ("" = not kept)
  int frame_count = 0;///< = the atlas's frame_count
  double fps = 0.0;   ///< = the atlas's fps
  MotionDescriptor motion;
};

/// A jump from frame `from_frame` of clip `from_clip` to frame `to_frame` of clip `to_clip`
/// (from_clip != to_clip), with its cost.
struct SetTransition {
  int from_clip = 0;
  int from_frame = 0;
  int to_clip = 0;
  int to_frame = 0;
  double cost = 0.0;
};

struct SetManifest {
  std::string format = kSetFormat;
  int version = kSetFormatVersion;
  std::string name;
  std::vector<SetClip> clips;
  std::vector<SetTransition> transitions;  ///< sorted by (from_clip, from_frame, cost, to_clip, to_frame)
};

std::string_view to_string(MotionKind k);
std::string_view to_string(MotionAxis a);
std::string_view to_string(MotionSense s);
std::optional<MotionKind> motion_kind_from_string(std::string_view s);
std::optional<MotionAxis> motion_axis_from_string(std::string_view s);
std::optional<MotionSense> motion_sense_from_string(std::string_view s);

nlohmann::json to_json(const SetManifest& m);
/// Missing keys, wrong types, out-of-range numbers, duplicate names, unsafe paths and
/// transitions outside their clips are reported into `diag` (file = `file`, key = JSON path).
SetManifest set_from_json(const nlohmann::json& j, const std::string& file, Diagnostics& diag);
/// Reads `dir`/set.json; nullopt with at least one diagnostic on any problem.
std::optional<SetManifest> read_set_manifest(const std::filesystem::path& dir, Diagnostics& diag);
/// Like read_set_manifest but throws np::UserError (exit 2) with the first problem.
SetManifest load_set_manifest(const std::filesystem::path& dir);
/// Validates and writes `dir`/set.json through a staged file (never half-written).
void write_set_manifest(const SetManifest& m, const std::filesystem::path& dir);

/// Checks `m` without touching the file system: format and version, names, descriptors
/// consistent with their kind, paths, frame counts, transitions inside their clips, sort order
/// and the bounds kMaxSetClips / kMaxSetTransitions. Problems go to `diag` under JSON key paths.
void validate_set_manifest(const SetManifest& m, const std::string& file, Diagnostics& diag);
/// True for a clip or set name: 1 to 64 characters of [a-z0-9_-].
bool is_valid_set_name(std::string_view name);
/// True when `path` is relative, has no "." or ".." component, no empty component, no '\\'
/// and no control character: joined to the set directory it stays inside it.
bool is_safe_relative_path(std::string_view path);
/// The set directory for `path`: `path` itself, or its parent if `path` names set.json.
std::filesystem::path set_dir_of(const std::filesystem::path& path);

}  // namespace np::atlas
