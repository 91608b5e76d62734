#pragma once
/// \file render_settings.hpp
/// The scene's `render:` section: how `bake render` draws frames. Parsed with the scene (so
/// `bake validate` checks it) and read back from the clip's stored scene text at render time.

#include <array>
#include <string>

#include "atlas/yaml_strict.hpp"

namespace np::bake {

struct RenderSettings {
  int frame_size_px = 256;  ///< side of one square frame, px (positive, even)
  int supersample = 2;      ///< n x n samples per pixel for antialiasing (1..4)
  std::array<double, 3> noodle_rgb = {0.88, 0.66, 0.30};  ///< base pasta colour, linear 0..1
  double color_variation = 0.08;                          ///< per-strand +- brightness jitter, 0..0.5
  std::array<double, 3> light_dir = {-0.4, -0.5, 1.0};    ///< towards the light (normalised on use)
  double ambient = 0.22;    ///< ambient term, 0..1
  double diffuse = 0.70;    ///< Lambert term, 0..2
  double specular = 0.40;   ///< strength of the strands' highlight, 0..2
  double shininess = 20.0;  ///< Kajiya-Kay exponent along the strand (higher: the highlight fades
                            ///< sooner where the strand turns from the light), > 0
  double tube_shininess = 6.0;   ///< exponent across the tube (higher: a thinner highlight line), > 0
  double occlusion = 0.60;  ///< darkening where strands lie under others and in gaps, 0..1
};

/// Reads a `render:` mapping; problems go to the reader's diagnostics. Calls `finish()`.
RenderSettings read_render_settings(yaml::MapReader render);

/// Reads only the `render:` section of a whole scene text (e.g. the scene a clip stores), with
/// the defaults above for everything absent; other sections are not looked at. `name` is the
/// file name diagnostics report (the clip's path). An empty text gives the defaults.
RenderSettings render_settings_from_scene_text(const std::string& scene_yaml, const std::string& name,
                                               Diagnostics& diag);

}  // namespace np::bake
