#include "bake/render/preview.hpp"

#include <algorithm>
#include <cmath>
#include <system_error>
#include <vector>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "atlas/diagnostics.hpp"
#include "atlas/png_file.hpp"
#include "atlas/staged_path.hpp"
#include "atlas/video_writer.hpp"

namespace fs = std::filesystem;

namespace np::render {
namespace {

/// The pan floor seen from above, `fill` (0..1] of the image wide: dark steel inside the rim,
/// near-black outside.
cv::Mat pan_background(int n, double fill) {
  cv::Mat bg(n, n, CV_8UC3, cv::Scalar(22, 22, 24));
  const cv::Point c(n / 2, n / 2);
  const int r = static_cast<int>(std::lround(0.5 * n * fill)) - 1;
  cv::circle(bg, c, r, cv::Scalar(58, 60, 64), cv::FILLED, cv::LINE_AA);
  cv::circle(bg, c, r, cv::Scalar(110, 112, 118), std::max(1, n / 128), cv::LINE_AA);
  return bg;
}

}  // namespace

cv::Mat composite_frame(const atlas::LoadedAtlas& a, int frame, double pan_diameter_m) {
  const atlas::Manifest& m = a.manifest;
  const int n = m.frame_width_px;
  // A frame may cover more than the pan (docs/atlas-format.md): the pan is drawn to its scale.
  const double fill = pan_diameter_m > 0.0 ? std::min(1.0, pan_diameter_m / m.extent_m) : 1.0;
  cv::Mat out = pan_background(n, fill);
  const atlas::LayerImages f = atlas::copy_frame(a, frame);
  const auto& c = m.centroid_uv[static_cast<std::size_t>(frame)];
  const int ox = static_cast<int>(std::lround((c[0] - 0.5) * n));
  const int oy = static_cast<int>(std::lround((c[1] - 0.5) * m.frame_height_px));
  for (int y = 0; y < f.height_px; ++y) {
    const int Y = y + oy;
    if (Y < 0 || Y >= out.rows) continue;
    auto* row = out.ptr<cv::Vec3b>(Y);
    for (int x = 0; x < f.width_px; ++x) {
      const int X = x + ox;
      if (X < 0 || X >= out.cols) continue;
      const std::uint8_t* p = &f.color[(static_cast<std::size_t>(y) * f.width_px + x) * 4];
      const int al = p[3];
      if (al == 0) continue;
      cv::Vec3b& o = row[X];
      // Straight alpha over the background (RGBA buffer -> BGR image).
      o[0] = static_cast<std::uint8_t>((p[2] * al + o[0] * (255 - al) + 127) / 255);
      o[1] = static_cast<std::uint8_t>((p[1] * al + o[1] * (255 - al) + 127) / 255);
      o[2] = static_cast<std::uint8_t>((p[0] * al + o[2] * (255 - al) + 127) / 255);
    }
  }
  return out;
}

fs::path contact_sheet_path_for(const fs::path& video) {
  return video.parent_path() / (video.stem().string() + "-contact-sheet.png");
}

PreviewResult write_preview(const atlas::LoadedAtlas& a, const fs::path& video, int sheet_frames, double pan_diameter_m) {
  const atlas::Manifest& m = a.manifest;
  const int n = m.frame_width_px;
  PreviewResult result;
  require_writable_parent(fs::absolute(video));

  // Video: the best codec this OpenCV has for the file asked for (H.264 in an .mp4), then
  // Motion-JPEG in a .avi beside it. A choice that opens but leaves an empty file (an encoder that
  // fails on the first frame) counts as failed too.
  struct Choice {
    VideoCodec codec;
    fs::path path;
  };
  fs::path avi = video;
  avi.replace_extension(".avi");
  std::vector<Choice> choices;
  for (const VideoCodec& c : video_codecs_for(video)) choices.push_back({c, video});
  if (avi != video) {
    for (const VideoCodec& c : video_codecs_for(avi)) choices.push_back({c, avi});
  }
  std::vector<VideoCodec> failed;
  for (const Choice& choice : choices) {
    const std::string ext = choice.path.extension().string();
    StagedPath staged(fs::absolute(choice.path), ".partial" + ext);
    cv::VideoWriter writer;
    if (open_video_writer(writer, staged.temp(), {&choice.codec, 1}, m.fps, n, n) < 0) {
      failed.push_back(choice.codec);
      continue;
    }
    for (int f = 0; f < m.frame_count; ++f) writer.write(composite_frame(a, f, pan_diameter_m));
    writer.release();
    std::error_code ec;
    if (!fs::is_regular_file(staged.temp(), ec) || fs::file_size(staged.temp(), ec) == 0) {
      failed.push_back(choice.codec);
      continue;
    }
    // Frames went in but the file is not whole: the disk filled up, and the next codec would too.
    const std::string problem = video_file_problem(staged.temp());
    if (!problem.empty()) {
      fail_io(choice.path.string(), "the preview video written " + problem + ", so it was not kept (disk full?)",
              "free space or drop --preview, then run again");
    }
    staged.commit();
    result.video = choice.path;
    result.codec = choice.codec.fourcc;
    if (!failed.empty()) result.warning = video_fallback_notice(failed, choice.codec, choice.path);
    break;
  }
  if (result.video.empty()) {
    result.warning = "warning: no video codec available (tried " + describe(failed) + "); only the contact sheet was written";
  }

  // Contact sheet: evenly spaced frames, 4 per row, each labelled with its frame index.
  const int k = std::clamp(sheet_frames, 1, m.frame_count);
  const int cols = std::min(4, k);
  const int rows = (k + cols - 1) / cols;
  cv::Mat sheet(rows * n, cols * n, CV_8UC3, cv::Scalar(0, 0, 0));
  for (int i = 0; i < k; ++i) {
    const int f = k == 1 ? 0 : static_cast<int>(std::lround(static_cast<double>(i) * (m.frame_count - 1) / (k - 1)));
    cv::Mat tile = sheet(cv::Rect((i % cols) * n, (i / cols) * n, n, n));
    composite_frame(a, f, pan_diameter_m).copyTo(tile);
    const double scale = std::max(0.3, n / 512.0);
    cv::putText(tile, "frame " + std::to_string(f), cv::Point(4, static_cast<int>(18 * scale) + 2),
                cv::FONT_HERSHEY_SIMPLEX, 0.5 * scale, cv::Scalar(230, 230, 230), 1, cv::LINE_AA);
  }
  result.contact_sheet = contact_sheet_path_for(video);
  const std::string problem = write_png_file(result.contact_sheet, sheet);
  if (!problem.empty()) {
    // The preview and its sheet are one output: neither half a sheet nor a video without one may
    // look finished after a failed run.
    std::error_code ec;
    fs::remove(result.contact_sheet, ec);
    if (!result.video.empty()) fs::remove(result.video, ec);
    fail_io(result.contact_sheet.string(), "cannot write the contact sheet: " + problem,
            "check free space and permissions");
  }
  return result;
}

}  // namespace np::render
