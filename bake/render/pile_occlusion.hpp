#pragma once
/// \file pile_occlusion.hpp
/// How buried and how shadowed each sample of a frame is, computed from the supersampled height
/// map alone (CV_32F, metres above the floor, 0 where no noodle is): what makes a pile read as
/// round strands over dark gaps instead of a flat mat.
///
///   * Burial: the local pile top is the height map's maximum over a square of `dilate_m`,
///     box-blurred over `blur_m` (so it rises gradually towards where a strand passes over);
///     a sample's depth under it, in noodle diameters D, is how far it lies under its neighbours.
///     Two scales are used: near (1.5 D / 2.5 D: contact shadows beside a crossing strand) and
///     wide (4 D / 8 D: the floor of a hole, strands at the bottom of the pile).
///     With u = u_near + 0.3 u_wide, ao = exp(-k u^1.5), k = kBurialPerD x occlusion: at the
///     default occlusion 0.6 a tube's flank (u = 0.5) keeps 71 % of its sky, a strand one
///     diameter under its neighbours 38 %, two diameters down 7 % (what the pile hides comes
///     back in part as bounced light, strand_shading.hpp).
///   * Cast shadows: from every covered sample a ray climbs towards the (directional) light over
///     the height map, one sample per step; the deepest blocker, measured in a penumbra that
///     widens with distance (a soft sun of about 11 degrees), sets the light's visibility.
///
/// Pure functions of their inputs: the same bits for any thread count.

#include <opencv2/core.hpp>

#include "bake/render/strand_shading.hpp"

namespace np::render {

/// ao per diameter of depth under the pile top, at occlusion = 1.
inline constexpr double kBurialPerD = 1.6;
/// Weight of the wide scale's depth against the near one's.
inline constexpr double kWideWeight = 0.3;

/// The local pile top over `height` (see the file comment), into `out` (same size, CV_32F);
/// `tmp` is scratch. Sizes are in metres at `sample_m` metres per sample.
void pile_top(const cv::Mat& height, double dilate_m, double blur_m, double sample_m, cv::Mat& tmp, cv::Mat& out);

/// Ambient visibility of a sample `depth_near_d` and `depth_wide_d` diameters under the near and
/// wide pile tops, for the scene's `occlusion` strength (0 = no darkening).
double burial_ao(double depth_near_d, double depth_wide_d, double occlusion);

/// Visibility (0..1) of the light from `light` (unit, z > 0) at every sample of `height` with a
/// height above 0, into `out` (CV_32F, 1 where empty). `diameter_m` sets the ray's start offset
/// and the smallest penumbra; shadows are followed up to 8 diameters across the floor.
void sun_visibility(const cv::Mat& height, const Dir3& light, double diameter_m, double sample_m, cv::Mat& out);

}  // namespace np::render
