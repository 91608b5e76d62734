#pragma once
/// \file sweep.hpp
/// The `sweep:` section of a set file (docs/set-format.md, "Sweeps"): one base scene and a grid
/// and/or list of cases of overrides, each combination one clip. Two steps, like the set file:
///   1. expand_sweep    (no scene opened) every combination in its stable order, each with its
///                      generated clip name and the set file's place of every override value;
///   2. load_sweep_scene the base scene's YAML with one combination's overrides set, emitted as
///                      the clip's scene text and loaded as a scene; the scene's problems with an
///                      override are reported at that override's place in the set file.

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

#include "atlas/diagnostics.hpp"
#include "bake/scene/scene.hpp"
#include "bake/scene/source_map.hpp"

namespace np::bake {

/// One scene key set by a sweep clip.
struct SweepOverride {
  std::string key;      ///< dotted scene key: "scene.seed", "tools[0].path.period_s"
  YAML::Node value;     ///< the value as written in the set file (an `A..B` item: one integer)
  std::string text;     ///< the value as written, one line (lists and maps in flow style)
  std::string set_key;  ///< where it was written: "sweep.grid.scene.seed", "sweep.cases[2].scene.seed"
  SourcePos pos;        ///< line:column of the value in the set file
};

/// One generated clip: its name and its overrides in name order (the case's keys, then the grid's).
struct SweepPoint {
  std::string name;
  std::vector<SweepOverride> overrides;
};

/// The expanded sweep.
struct SweepSpec {
  SourcePos pos;                   ///< line:column of the `sweep` key
  std::vector<SweepPoint> points;  ///< every combination, cases outermost, then grid keys as written
};

/// Step 1: the combinations of `sweep` (the mapping under the set file's `sweep` key; its `grid`
/// and `cases` are read here, the other keys by the set file's reader). Clip names start with
/// `prefix` + "-" unless it is empty. More than `max_points` combinations, a malformed key or
/// value list, colliding or too long names are reported into `diag` with `file`'s line:column.
SweepSpec expand_sweep(const YAML::Node& sweep, SourcePos pos, const std::string& file, const std::string& prefix,
                       int max_points, Diagnostics& diag);

/// Step 2: the scene of `point`: `base` (the base scene's parsed root, named `base_label` in the
/// generated text's first line) with every override set, emitted and loaded under the name
/// `scene_name`. A problem the scene reports at (or inside, or at a key created for) an override's
/// key is reported at that override's place in `set_file`; any other one at the sweep's place,
/// naming the clip. nullopt when the scene does not load. Identical lines are reported once, so
/// a bad value shared by many clips is one line.
std::optional<Scene> load_sweep_scene(const YAML::Node& base, const std::string& base_label, const SweepPoint& point,
                                      const std::string& scene_name, const std::string& set_file, SourcePos sweep_pos,
                                      Diagnostics& diag);

/// The scene text `load_sweep_scene` loads (nullopt, reported, when an override's path cannot be
/// set: through a scalar or a list index that the base scene does not have).
std::optional<std::string> sweep_scene_text(const YAML::Node& base, const std::string& base_label,
                                            const SweepPoint& point, const std::string& set_file, Diagnostics& diag);

/// `text` made a clip-name part: A-Z lowercased, a-z 0-9 _ kept, '.' -> 'p', '-' -> 'm', and each
/// run of other characters one '-' between kept ones (dropped at the ends): "0.05" -> "0p05",
/// "-1e-3" -> "m1em3", "[0.02, 0]" -> "0p02-0".
std::string sweep_name_part(const std::string& text);

/// The override of `point` that sets `scene_key` (that key itself or a section holding it), or null.
const SweepOverride* sweep_override_of(const SweepPoint& point, const std::string& scene_key);

/// "scene.seed=3, noodles.bend_stiffness=0.05": a clip's overrides for messages.
std::string sweep_overrides_text(const SweepPoint& point);

/// Adds `d` unless an identical line is already in `diag`: a sweep's clips share their places in
/// the set file, so one bad value must not repeat once per clip.
void add_once(Diagnostics& diag, Diagnostic d);

}  // namespace np::bake
