#include "bake/render/pile_occlusion.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

namespace np::render {
namespace {

/// Odd kernel side covering about `m` metres at `sample_m` per sample (at least 3).
int kernel_px(double m, double sample_m) {
  const int k = 2 * static_cast<int>(std::lround(0.5 * m / sample_m)) + 1;
  return std::max(3, k);
}

/// A ray from a sample towards the light over the height map, one sample across per step.
struct ShadowMarch {
  double di = 0.0, dj = 0.0;     // columns and rows per step
  double rise_m = 0.0;           // the ray's climb per step
  double top_m = 0.0;            // the highest noodle top in the frame
  double bias_m = 0.0;           // start offset, so a sample does not shadow itself
  double soft0_m = 0.0;          // penumbra at the start
  double soft_per_step_m = 0.0;  // penumbra growth per step
  int steps = 0;

  /// The light's visibility at sample (i, j) of height h0.
  float visibility(const cv::Mat& h, int i, int j, float h0) const {
    double worst = 0.0;
    for (int k = 1; k <= steps; ++k) {
      const double ray = h0 + bias_m + k * rise_m;
      if (ray >= top_m) break;  // above every noodle: nothing further can block
      const int x = static_cast<int>(std::lround(i + k * di));
      const int y = static_cast<int>(std::lround(j + k * dj));
      if (x < 0 || y < 0 || x >= h.cols || y >= h.rows) break;  // frames hold every noodle
      const double blocked = h.ptr<float>(y)[x] - ray;
      if (blocked > 0.0) worst = std::max(worst, blocked / (soft0_m + k * soft_per_step_m));
    }
    return static_cast<float>(1.0 - std::min(1.0, worst));
  }
};

}  // namespace

void pile_top(const cv::Mat& height, double dilate_m, double blur_m, double sample_m, cv::Mat& tmp, cv::Mat& out) {
  const int dk = kernel_px(dilate_m, sample_m);
  const int bk = kernel_px(blur_m, sample_m);
  cv::dilate(height, tmp, cv::getStructuringElement(cv::MORPH_RECT, cv::Size(dk, dk)));
  cv::blur(tmp, out, cv::Size(bk, bk), cv::Point(-1, -1), cv::BORDER_REPLICATE);
}

double burial_ao(double depth_near_d, double depth_wide_d, double occlusion) {
  const double u = std::max(0.0, depth_near_d) + kWideWeight * std::max(0.0, depth_wide_d);
  // u^1.5: a flank half a diameter down stays bright, a strand two diameters down goes dark.
  return std::exp(-kBurialPerD * occlusion * u * std::sqrt(u));
}

void sun_visibility(const cv::Mat& height, const Dir3& light, double diameter_m, double sample_m, cv::Mat& out) {
  out.create(height.size(), CV_32F);
  out.setTo(1.0f);
  const double lxy = std::hypot(light[0], light[1]);
  if (lxy < 1e-6 || light[2] <= 0.0) return;  // light from straight above casts no visible shadow
  ShadowMarch m;
  cv::minMaxLoc(height, nullptr, &m.top_m);
  m.di = light[0] / lxy;   // columns run along +x
  m.dj = -light[1] / lxy;  // rows run along -y
  m.rise_m = sample_m * light[2] / lxy;
  m.bias_m = 0.1 * diameter_m;
  m.soft0_m = 0.2 * diameter_m;
  // The penumbra widens by tan(11 deg) of the distance along the ray: blockers far away blur.
  m.soft_per_step_m = 0.2 * sample_m / lxy;
  m.steps = static_cast<int>(std::ceil(8.0 * diameter_m / sample_m));
  for (int j = 0; j < height.rows; ++j) {
    const float* h = height.ptr<float>(j);
    float* o = out.ptr<float>(j);
    for (int i = 0; i < height.cols; ++i) {
      if (h[i] > 0.0f) o[i] = m.visibility(height, i, j, h[i]);
    }
  }
}

}  // namespace np::render
