#pragma once
/// \file scenes.hpp
/// Inline scenes shared by the end-to-end tests: small enough to bake in well under a second.

#include <string>

namespace np::test {

/// 4 noodles x 5 masses in a 16 cm pan with one circling chopstick, at 28 fps for `duration_s`
/// (a YAML number, e.g. "1.0" = 28 frames). `extra_noodles` lines go inside `noodles:` (two-space
/// indented), `tail` is appended as further top-level sections. Line numbers are stable: the
/// `noodles:` keys start on line 3, `extra_noodles` on line 8.
inline std::string tiny_scene(const std::string& extra_noodles = "",
                              const std::string& tail = "output: {checkpoint_every_s: 0.2}\n",
                              const std::string& duration_s = "1.0") {
  return "scene: {name: tiny, seed: 11, duration_s: " + duration_s + ", fps: 28}\n"
         "pan: {radius_m: 0.08, wall_height_m: 0.04}\n"
         "noodles:\n"
         "  count: 4\n"
         "  masses_per_noodle: 5\n"
         "  length_m: 0.06\n"
         "  diameter_m: 0.002\n"
         "  mass_kg: 0.0003\n" +
         extra_noodles +
         "tools:\n"
         "  - {radius_m: 0.004, height_m: 0.05, path: {kind: circle, radius_m: 0.03, period_s: 1.0}}\n"
         "solver: {integrator: xpbd, dt_s: 0.008928571428571428, substeps: 2}\n" +
         tail;
}

}  // namespace np::test
