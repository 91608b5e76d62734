#include "tests/player/view/look_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <opencv2/imgproc.hpp>

namespace np::test {

MaskStats measure_mask(const std::vector<std::uint8_t>& rgba, int width, int height) {
  MaskStats s;
  double share = 0.0;
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  for (std::size_t k = 0; k < n && 4 * k + 3 < rgba.size(); ++k) {
    const std::uint8_t* p = &rgba[4 * k];
    s.outline_px += p[0] >= 128;
    if (p[2] < 128) continue;
    ++s.food_px;
    share += p[1] / 255.0;
    s.textured_px += p[1] >= 128;
    s.base_only_px += p[1] < 13;
  }
  s.strand_share = s.food_px > 0 ? share / s.food_px : 0.0;
  return s;
}

namespace {

// The red mask's largest outer contour, every pixel of it.
std::vector<cv::Point> outline(const std::vector<std::uint8_t>& rgba, int width, int height) {
  cv::Mat mask(height, width, CV_8U);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) mask.at<std::uint8_t>(y, x) = rgba[4 * (static_cast<std::size_t>(y) * width + x)] >= 128 ? 255 : 0;
  }
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  if (contours.empty()) return {};
  return *std::max_element(contours.begin(), contours.end(), [](const auto& a, const auto& b) { return a.size() < b.size(); });
}

}  // namespace

double outline_max_dent_deg(const std::vector<std::uint8_t>& rgba, int width, int height, int chord_px, int* at_x, int* at_y) {
  const std::vector<cv::Point> c = outline(rgba, width, height);
  const int n = static_cast<int>(c.size());
  if (n < 4 * chord_px) return 0.0;
  const double sense = cv::contourArea(c, true) >= 0.0 ? 1.0 : -1.0;  // the outline's own turning sense
  double worst = 0.0;
  for (int i = 0; i < n; ++i) {
    // Skip where the outline runs along the frame's border: that is the image's edge, not the food's.
    const cv::Point& p = c[static_cast<std::size_t>(i)];
    if (p.x <= 0 || p.y <= 0 || p.x >= width - 1 || p.y >= height - 1) continue;
    const cv::Point a = p - c[static_cast<std::size_t>((i - chord_px + n) % n)];
    const cv::Point b = c[static_cast<std::size_t>((i + chord_px) % n)] - p;
    const double turn = std::atan2(static_cast<double>(a.x) * b.y - static_cast<double>(a.y) * b.x,
                                   static_cast<double>(a.x) * b.x + static_cast<double>(a.y) * b.y);
    const double dent = -sense * turn * 180.0 / std::numbers::pi;
    if (dent <= worst) continue;
    worst = dent;
    if (at_x != nullptr) *at_x = p.x;
    if (at_y != nullptr) *at_y = p.y;
  }
  return worst;
}

}  // namespace np::test
