#pragma once
/// \file set_transitions.hpp
/// Cross-clip transitions of a clip set (docs/set-format.md): pairs of frames in two different
/// clips of one portion whose noodle states are close, so a player can switch clips without a
/// visible jump. The cost is the in-clip cost of transitions.hpp, measured across two clips and
/// with positions in the pan's frame (Clip::pan_frame_positions), the frame the atlas shows:
///
///   X_c,k,i = p_c,k,i - c_c,k             mass i of atlas frame k of clip c, relative to that
///                                         frame's centroid, both in the pan's frame
///   V_c,k,i = (X_c,k+1,i - X_c,k-1,i) / 2 per-frame displacement within the atlas's frames
///                                         (one-sided at its first and last frame)
///   cost(a:k, b:l) = sqrt( mean_i |X_a,k,i - X_b,l,i|^2 + w^2 mean_i |V_a,k,i - V_b,l,i|^2 ) / D
///
/// with D the mean of the two clips' mean noodle diameters. Noodle i of one clip is compared
/// with noodle i of the other, so both must have the same strands (one portion).
///
/// Selection, per ordered clip pair (a, b): for each source frame k of a, its `per_frame`
/// cheapest targets l of b with cost <= max_cost (ties: lower l first); then, if `per_pair` > 0,
/// only the `per_pair` cheapest of those (ties: lower k, then lower l), and with
/// `min_gap_frames` > 0 a candidate is dropped when a cheaper kept one of the same pair starts
/// fewer than min_gap_frames frames from it (spreads the switch points over the clip).
///
/// Speed: the cross terms X_a,k . X_b,l come from one matrix product per unordered clip pair
/// (the velocity cross terms follow from the same product, since V is a difference of X), so a
/// search costs about F_a F_b 3P multiply-adds per pair, and every kept cost is recomputed
/// directly so reported values match the definition exactly.

#include <vector>

#include "atlas/set_manifest.hpp"
#include "bake/clip/clip.hpp"

namespace np::render {

struct SetTransitionOptions {
  double max_cost = 2.0;                ///< keep costs <= this, noodle diameters (> 0)
  int per_frame = 2;                    ///< targets kept per source frame and target clip, >= 1
  int per_pair = 0;                     ///< at most this many per ordered clip pair; 0 = no cap
  int min_gap_frames = 0;               ///< kept source frames of one pair at least this far apart; 0 = off
  double velocity_weight_frames = 4.0;  ///< w above
};

/// One clip's atlas frames as the search needs them: centroid-relative pan-frame positions.
struct SetClipFeatures {
  int frames = 0;
  int masses = 0;
  double diameter_m = 0.0;  ///< the clip's mean noodle diameter
  std::vector<double> rel;  ///< [F x P x 3] X_k,i, m (frame-major: frame k is 3P values)
};

/// Features of clip frames [first_frame, first_frame + frame_count) (the atlas's frames).
SetClipFeatures set_clip_features(const clip::Clip& clip, int first_frame, int frame_count);

/// cost(a:k, b:l) computed directly from the definition.
double set_transition_cost(const SetClipFeatures& a, int k, const SetClipFeatures& b, int l,
                           double velocity_weight_frames);

/// Every kept transition between the clips (indices into `clips`), sorted by (from_clip,
/// from_frame, cost, to_clip, to_frame) as set.json wants. Work is split over `threads`
/// workers by fixed clip pairs; the result does not depend on `threads`. All clips must have
/// the same mass count. Stops early, with a partial list, once np::interrupt_requested().
std::vector<atlas::SetTransition> find_set_transitions(const std::vector<SetClipFeatures>& clips,
                                                       const SetTransitionOptions& options, int threads);

}  // namespace np::render
