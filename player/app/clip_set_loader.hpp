#pragma once
/// \file clip_set_loader.hpp
/// What `--atlas DIR` (or kiosk.yaml's `atlas:`) names, loaded: a clip set (DIR/set.json, format
/// "noodlepan-set", docs/set-format.md) with every clip's atlas, or a plain atlas directory,
/// which is a set of one rest clip. Every user error is an np::UserError (exit 2) whose one line
/// names the file and the key.
///
/// Checked for a set: set.json itself (atlas/set_manifest.cpp); each clip's atlas in full
/// (manifest and every page, as for a single atlas); and that the atlas's frame_count and fps are
/// the ones set.json lists for the clip. Not required: the same frame size, extent or height
/// scale in every clip (the view samples each clip with its own).

#include <filesystem>
#include <string>
#include <vector>

#include "atlas/manifest_images.hpp"
#include "atlas/set_manifest.hpp"
#include "player/model/food_model.hpp"

namespace np::app {

struct LoadedClipSet {
  std::filesystem::path dir;              ///< the set (or atlas) directory
  bool is_set = false;                    ///< DIR/set.json was read (else a plain atlas)
  std::string name;                       ///< the set's name ("" for a plain atlas)
  std::vector<std::string> clip_names;    ///< [C] set.json names ("atlas" for a plain atlas)
  std::vector<atlas::LoadedAtlas> atlases;///< [C] every clip's pixels
  food::ClipSetSpec spec;                 ///< what the model plays: loops, motions, set transitions
};

/// The model's view of one motion descriptor.
food::Motion to_motion(const atlas::MotionDescriptor& d);

/// Loads `dir`: a set when DIR/set.json exists (or `dir` is a set.json), else a plain atlas.
LoadedClipSet load_clip_set(const std::filesystem::path& dir);

}  // namespace np::app
