#include "bake/render/pile_occlusion.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace np::render {
namespace {

/// Odd kernel side covering about `m` metres at `sample_m` per sample (at least 3).
int kernel_px(double m, double sample_m) {
  const int k = 2 * static_cast<int>(std::lround(0.5 * m / sample_m)) + 1;
  return std::max(3, k);
}

/// One step of a ray towards the light: where it lands, relative to its sample, and how high.
struct ShadowStep {
  int dx = 0, dy = 0;     // columns and rows from the ray's sample
  double rise_m = 0.0;    // the ray's height above its start (plus the start offset)
  double inv_soft = 0.0;  // 1 / penumbra width there, 1/m
};

/// The light's visibility at sample (i, j) of height h0, marching `steps` (the same offsets for
/// every sample: the march costs no rounding per sample).
float visibility(const cv::Mat& h, int i, int j, float h0, const std::vector<ShadowStep>& steps, double top_m) {
  double worst = 0.0;
  for (const ShadowStep& st : steps) {
    const double ray = h0 + st.rise_m;
    if (ray >= top_m) break;  // above every noodle: nothing further can block
    const int x = i + st.dx;
    const int y = j + st.dy;
    if (x < 0 || y < 0 || x >= h.cols || y >= h.rows) break;  // frames hold every noodle
    worst = std::max(worst, (h.ptr<float>(y)[x] - ray) * st.inv_soft);
    if (worst >= 1.0) return 0.0f;
  }
  return static_cast<float>(1.0 - worst);
}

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
  double top_m = 0.0;
  cv::minMaxLoc(height, nullptr, &top_m);
  std::vector<ShadowStep> steps(static_cast<std::size_t>(std::ceil(8.0 * diameter_m / sample_m)));
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const double t = static_cast<double>(k + 1);  // samples travelled across the floor
    ShadowStep& st = steps[k];
    st.dx = static_cast<int>(std::lround(t * light[0] / lxy));   // columns run along +x
    st.dy = static_cast<int>(std::lround(-t * light[1] / lxy));  // rows run along -y
    st.rise_m = 0.1 * diameter_m + t * sample_m * light[2] / lxy;
    // The penumbra widens by tan(11 deg) of the distance along the ray: blockers far away blur.
    st.inv_soft = 1.0 / (0.2 * diameter_m + 0.2 * t * sample_m / lxy);
  }
  for (int j = 0; j < height.rows; ++j) {
    const float* h = height.ptr<float>(j);
    float* o = out.ptr<float>(j);
    for (int i = 0; i < height.cols; ++i) {
      if (h[i] > 0.0f) o[i] = visibility(height, i, j, h[i], steps, top_m);
    }
  }
}

}  // namespace np::render
