#pragma once
/// \file strand_shading.hpp
/// How one sample of a noodle is lit, in linear light, for the orthographic top view (viewer at
/// +z). A cooked noodle is a glossy tube, so its look has three parts:
///
///   * diffuse: Lambert on the tube's exact normal n times the light's visibility `sun` (cast
///     shadows, pile_occlusion.hpp), plus an ambient sky term that falls off towards the tube's
///     flanks, (1 + n_z) / 2 (a flank sees half the sky): a bright round top, darker flanks;
///   * specular, anisotropic (after Kajiya & Kay 1989 and the R lobe of Marschner et al. 2003):
///     along the strand, Kajiya-Kay's cone term  sin(T,L) sin(T,V) - (T.L)(T.V)  (1 where the
///     viewer lies on the cone of mirror directions of the light about the tangent T) raised to
///     `shininess`; across the tube, the lobe  max(0, n . H_perp)^tube_shininess, with H_perp the
///     half vector's part normal to T, so the highlight is a thin line running along the strand
///     where the tube faces H, and fades where the strand turns away from the light;
///   * occlusion `ao` (how buried the sample is, pile_occlusion.hpp) darkens the ambient fully,
///     the direct light by half as much, and the highlight fully; of the sky the pile hides,
///     15 % comes back bounced off the other noodles, tinted by the albedo once more (so the
///     deepest gaps are a dark pasta brown, about 35/255, never black).
///
/// Highlights are white (a dielectric's reflection keeps the light's colour). A sample without a
/// tangent (a one-mass noodle drawn as a sphere) gets an isotropic Blinn-Phong lobe instead.

#include <array>

#include "bake/scene/render_settings.hpp"

namespace np::render {

using Rgb = std::array<double, 3>;
using Dir3 = std::array<double, 3>;

/// One rasterised sample as the shader sees it.
struct SurfacePoint {
  Dir3 n{0.0, 0.0, 1.0};  ///< unit outward normal
  Dir3 t{0.0, 0.0, 0.0};  ///< unit strand tangent (sign irrelevant); all 0 for no tangent
  double ao = 1.0;        ///< ambient visibility, 0..1 (1 = nothing above)
  double sun = 1.0;       ///< visibility of the light, 0..1 (0 = in a cast shadow)
};

class StrandShader {
 public:
  explicit StrandShader(const bake::RenderSettings& settings);

  /// Linear rgb of `p` on a strand of linear albedo `albedo` (may exceed 1 in a highlight).
  Rgb shade(const SurfacePoint& p, const Rgb& albedo) const;

  /// The specular term alone (before `sun` and `ao`), >= 0.
  double highlight(const Dir3& n, const Dir3& t) const;

  const Dir3& light() const { return light_; }

 private:
  bake::RenderSettings settings_;
  Dir3 light_{};  ///< unit vector towards the light
  Dir3 half_{};   ///< unit half vector between the light and the +z viewer
};

}  // namespace np::render
