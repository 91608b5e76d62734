#pragma once
/// \file scene.hpp
/// A bake scene (docs/scene.md is the user-facing reference): the YAML file turned into the
/// simulation's `ModelSpec`, the renderer's `RenderSettings` and the bake's output settings.
///
/// Loading runs in three steps, each reporting into one `Diagnostics` so the user sees every
/// problem at once, one line each with file:line:column and the key:
///   1. parse    (scene_parse.cpp)    strict YAML -> values with documented defaults; unknown keys,
///                                    wrong types and out-of-range numbers are reported here;
///   2. spec     the `Scene` struct below, plain numbers;
///   3. validate (scene_validate.cpp) cross-field checks (diameter < segment length, tools inside
///                                    the pan, keyframes sorted, ...), reported at the key's place.

#include <optional>
#include <string>

#include "atlas/diagnostics.hpp"
#include "bake/scene/render_settings.hpp"
#include "bake/scene/source_map.hpp"
#include "bake/sim/spec.hpp"

namespace np::bake {

/// The scene's `output:` section: how `bake simulate` writes its clip.
struct OutputSettings {
  double checkpoint_every_s = 1.0;  ///< simulated seconds between checkpoints in the clip, > 0
};

/// A loaded scene.
struct Scene {
  std::string file;         ///< path as given (diagnostics name it)
  std::string text;         ///< the file's full text (stored in clip.h5 as scene_yaml)
  sim::ModelSpec model;     ///< everything the simulation needs
  RenderSettings render;    ///< the `render:` section
  OutputSettings output;    ///< the `output:` section
  SourceMap where;          ///< line:column of every key, for diagnostics after parsing

  /// Frames the bake records: round(duration_s * fps), frame f at t = f / fps (frame 0 is the
  /// initial state).
  int frame_count() const;
};

/// Parses and validates the scene file at `path`. Returns nullopt (with every problem in `diag`)
/// if anything is wrong; a scene returned is ready for `sim::compile_model`.
std::optional<Scene> load_scene(const std::string& path, Diagnostics& diag);

/// Same, from `text` that claims to come from the file `name` (tests, resumed clips).
std::optional<Scene> load_scene_text(const std::string& text, const std::string& name, Diagnostics& diag);

/// Step 1: reads every known key of `doc` into a Scene (defaults for absent keys), reporting
/// unknown keys, wrong types and out-of-range values. Does not run the cross-field checks.
Scene parse_scene(const yaml::Document& doc, Diagnostics& diag);

/// Step 3: the cross-field checks on a parsed scene; reports at the offending key's place.
void validate_scene(const Scene& scene, Diagnostics& diag);

/// Spelling of the enums in scene files (docs/scene.md).
const char* integrator_name(sim::Integrator i);
const char* contact_model_name(sim::ContactModel m);
const char* broadphase_name(sim::Broadphase b);
const char* path_kind_name(sim::PathKind k);

}  // namespace np::bake
