#pragma once
/// \file transitions.hpp
/// The atlas's transition table (SPEC C4, after Schödl et al. 2000, "Video Textures"): pairs of
/// frames whose simulated noodle states are close, so a player can jump between them instead of
/// only playing ping-pong. Measured on the clip's positions, never on pixels.
///
/// State distance of frames a and b (docs/atlas-format.md gives the same definition):
///
///   X_f,i = x_f,i - c_f                     mass i relative to frame f's centroid (SPEC C3: the
///                                           frame image is centred on c_f, so this is what shows)
///   V_f,i = (X_f+1,i - X_f-1,i) / 2         per-frame displacement (one-sided at the clip's ends)
///   cost(a, b) = sqrt( mean_i |X_a,i - X_b,i|^2 + w^2 mean_i |V_a,i - V_b,i|^2 ) / D
///
/// with D the mean noodle diameter and w = `velocity_weight_frames` (a velocity mismatch counts as
/// the position error it builds up over w frames). cost(a, a) = 0; cost 1 means "the noodles are,
/// on average, one diameter away from where they should be".
///
/// The table keeps, for each frame `from`, up to `per_frame` targets `to` with
/// |from - to| >= min_gap_frames (jumping to a neighbour is trivial and useless) and
/// cost <= max_cost, cheapest first; the list is sorted by (from, cost, to).

#include <vector>

#include "atlas/manifest.hpp"
#include "bake/clip/clip.hpp"

namespace np::render {

struct TransitionOptions {
  int min_gap_frames = 0;              ///< 0: automatic, max(8, fps / 2) frames
  int per_frame = 2;                   ///< best targets kept per source frame
  double max_cost = 1.0;               ///< in noodle diameters
  double velocity_weight_frames = 4.0; ///< w above
};

/// Centroid-relative positions and per-frame displacements of every frame, ready for distances.
struct StateFeatures {
  int frames = 0;
  int masses = 0;
  double diameter_m = 0.0;           ///< D
  double velocity_weight = 0.0;      ///< w
  std::vector<double> rel;           ///< [F x P x 3] X_f,i, m
  std::vector<double> vel;           ///< [F x P x 3] V_f,i, m per frame
};

/// Computes the features of `clip` (uses /frames/centroid; recomputes it if absent).
StateFeatures state_features(const clip::Clip& clip, double velocity_weight_frames);

/// cost(a, b) as defined above.
double transition_cost(const StateFeatures& f, int a, int b);

/// The RMS centroid-relative position distance of frames a and b divided by D (the position term
/// of the cost alone), for checking that pairs really are close in state.
double position_distance(const StateFeatures& f, int a, int b);

/// The transition table of `clip` (see the file comment). Deterministic.
std::vector<atlas::Transition> find_transitions(const clip::Clip& clip, const TransitionOptions& options);

/// The automatic minimum gap for `fps`.
int auto_min_gap_frames(double fps);

}  // namespace np::render
