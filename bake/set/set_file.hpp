#pragma once
/// \file set_file.hpp
/// The clip-set file (YAML, docs/set-format.md): a set name, its clips (each a scene file, the
/// render options `bake render` has, and the motion descriptor the player matches) and the
/// knobs of the cross-clip transition search, and optionally a sweep (bake/set/sweep.hpp) whose
/// combinations of scene overrides are further clips. Loaded strictly like a scene:
///   1. parse     strict YAML; unknown keys, wrong types, out-of-range numbers and motion keys
///                that do not apply to the motion's kind are reported at file:line:column;
///   2. validate  every scene exists and loads (bake/scene; a sweep clip's is generated from the
///                base scene, its problems reported at the override), clip names are unique, all
///                clips share one portion (noodle count, masses per noodle) and one fps, and
///                render ranges fit the scene's frames.

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "atlas/diagnostics.hpp"
#include "atlas/set_manifest.hpp"
#include "bake/render/set_transitions.hpp"
#include "bake/scene/scene.hpp"
#include "bake/scene/source_map.hpp"
#include "bake/set/sweep.hpp"

namespace np::bake {

/// The `render:` options of one clip: those of `bake render` (absent = its default).
struct SetRenderOptions {
  int first_frame = 0;               ///< first clip frame in the atlas, >= 0
  std::optional<int> frame_count;    ///< frames from first_frame; absent: to the clip's end
  std::optional<int> frame_size_px;  ///< absent: the scene's render.frame_size_px
  std::optional<int> supersample;    ///< absent: the scene's render.supersample
  int png_compression = 3;           ///< zlib level of the PNG pages, 0..9
};

/// One clip of the set.
struct SetClipSpec {
  std::string name;                  ///< [a-z0-9_-]+, unique; also its directory under OUTDIR
  std::string scene;                 ///< the scene path as written (a sweep clip: its base scene)
  std::filesystem::path scene_path;  ///< the scene path resolved against the set file's directory
  SetRenderOptions render;
  atlas::MotionDescriptor motion;
  std::string where;  ///< key path of this clip in the set file ("clips[2]"; a sweep clip "sweep[3]")
  /// A sweep clip's scene text: the base scene with `overrides` set (what `bake set` writes to
  /// OUTDIR/<clip>/scene.yaml and simulates). Empty for the clips of `clips:`, and filled by
  /// load_set, not parse_set_file (which opens no scene).
  std::string generated_scene;
  /// A sweep clip's overrides in name order: (dotted scene key, value as written). Empty otherwise.
  std::vector<std::pair<std::string, std::string>> overrides;
  int sweep_point = -1;  ///< index in SetFile::sweep->points; -1 for the clips of `clips:`
};

/// A parsed set file.
struct SetFile {
  std::string file;                ///< path as given (diagnostics name it)
  std::string name;                ///< the set's name, [a-z0-9_-]+
  std::vector<SetClipSpec> clips;  ///< those of `clips:`, then the sweep's in its order
  std::optional<SweepSpec> sweep;  ///< the `sweep:` section, if written
  render::SetTransitionOptions transitions;
  SourceMap where;  ///< line:column of every key
};

/// A set file with every scene loaded: what `bake set` bakes.
struct LoadedSet {
  SetFile set;
  std::vector<Scene> scenes;  ///< one per clip, in order (a sweep clip's: loaded from generated_scene)
  /// Frames each clip's atlas will hold (its render range).
  std::vector<int> atlas_frames;
};

/// Step 1: reads `path` strictly (no scene is opened). nullopt with every problem in `diag`.
std::optional<SetFile> parse_set_file(const std::string& path, Diagnostics& diag);
/// Same, from `text` that claims to come from the file `name`.
std::optional<SetFile> parse_set_text(const std::string& text, const std::string& name, Diagnostics& diag);
/// Steps 1 and 2: parses `path` and loads and cross-checks every scene.
std::optional<LoadedSet> load_set(const std::string& path, Diagnostics& diag);

}  // namespace np::bake
