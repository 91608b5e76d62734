#include "tests/player/app/tiny_atlas.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "atlas/manifest_io.hpp"

namespace np::test {

std::filesystem::path write_tiny_atlas(const std::filesystem::path& dir, const TinyAtlasSpec& spec) {
  std::filesystem::create_directories(dir);
  atlas::Manifest m;
  m.frame_width_px = spec.frame_px;
  m.frame_height_px = spec.frame_px;
  m.extent_m = spec.extent_m;
  m.height_scale_m = 1e-6;
  m.fps = spec.fps;
  m.frame_count = spec.frame_count;
  m.loop_mode = "pingpong";
  m.source_clip = "tiny.h5";
  m.source_sha256 = std::string(64, '0');
  const int per_page = spec.cols * spec.rows;
  const int pages = (spec.frame_count + per_page - 1) / per_page;
  for (int p = 0; p < pages; ++p) {
    const int first = p * per_page;
    const int n = std::min(per_page, spec.frame_count - first);
    const int rows = (n + spec.cols - 1) / spec.cols;
    const int cols = p == pages - 1 && rows == 1 ? n : spec.cols;
    cv::Mat color(rows * spec.frame_px, cols * spec.frame_px, CV_8UC4, cv::Scalar(0, 0, 0, 0));
    cv::Mat normal(rows * spec.frame_px, cols * spec.frame_px, CV_8UC3, cv::Scalar(255, 128, 128));  // BGR: +z
    cv::Mat height(rows * spec.frame_px, cols * spec.frame_px, CV_16UC1, cv::Scalar(0));
    for (int k = 0; k < n; ++k) {
      const int f = first + k;
      const cv::Point origin((k % cols) * spec.frame_px, (k / cols) * spec.frame_px);
      const double turn = 2.0 * std::numbers::pi * f / spec.frame_count;
      const double c = 0.5 * spec.frame_px;
      const int half = spec.strands / 2;
      for (int s = -half; s <= spec.strands - 1 - half; ++s) {  // parallel strands through the frame, turned by f
        const double off = s * spec.frame_px / (spec.strands + 2.0);
        const cv::Point2d dir(std::cos(turn), std::sin(turn));
        const cv::Point2d nrm(-dir.y, dir.x);
        const cv::Point2d a = cv::Point2d(c, c) + nrm * off - dir * (0.5 * spec.length * spec.frame_px);
        const cv::Point2d b = cv::Point2d(c, c) + nrm * off + dir * (0.5 * spec.length * spec.frame_px);
        const cv::Scalar bgra(spec.strand_bgr[0], spec.strand_bgr[1], spec.strand_bgr[2], 255);
        cv::line(color, origin + cv::Point(a), origin + cv::Point(b), bgra, spec.strand_px, cv::LINE_8);
      }
    }
    char name[64];
    std::snprintf(name, sizeof name, "color-%03d.png", p);
    atlas::Page page;
    page.color = name;
    std::snprintf(name, sizeof name, "normal-%03d.png", p);
    page.normal = name;
    std::snprintf(name, sizeof name, "height-%03d.png", p);
    page.height = name;
    page.first_frame = first;
    page.cols = cols;
    page.rows = rows;
    cv::imwrite((dir / page.color).string(), color);
    cv::imwrite((dir / page.normal).string(), normal);
    cv::imwrite((dir / page.height).string(), height);
    m.pages.push_back(page);
  }
  m.centroid_uv.assign(static_cast<std::size_t>(spec.frame_count), {0.5, 0.5});
  atlas::write_manifest(m, dir);
  return dir;
}

std::filesystem::path write_tiny_set(const std::filesystem::path& dir, const std::vector<TinySetClip>& clips,
                                     const std::vector<atlas::SetTransition>& transitions) {
  atlas::SetManifest m;
  m.name = "tiny";
  for (const TinySetClip& c : clips) {
    write_tiny_atlas(dir / c.name / "atlas", c.atlas);
    atlas::SetClip sc;
    sc.name = c.name;
    sc.atlas = c.name + "/atlas";
    sc.frame_count = c.atlas.frame_count;
    sc.fps = c.atlas.fps;
    sc.motion = c.motion;
    m.clips.push_back(sc);
  }
  m.transitions = transitions;
  atlas::write_set_manifest(m, dir);
  return dir;
}

}  // namespace np::test
