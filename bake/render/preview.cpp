#include "bake/render/preview.hpp"

#include <algorithm>
#include <cmath>
#include <system_error>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "atlas/diagnostics.hpp"
#include "atlas/staged_path.hpp"

namespace fs = std::filesystem;

namespace np::render {
namespace {

/// The pan floor seen from above: dark steel inside the rim, near-black outside.
cv::Mat pan_background(int n) {
  cv::Mat bg(n, n, CV_8UC3, cv::Scalar(22, 22, 24));
  const cv::Point c(n / 2, n / 2);
  const int r = n / 2 - 1;
  cv::circle(bg, c, r, cv::Scalar(58, 60, 64), cv::FILLED, cv::LINE_AA);
  cv::circle(bg, c, r, cv::Scalar(110, 112, 118), std::max(1, n / 128), cv::LINE_AA);
  return bg;
}

bool open_writer(cv::VideoWriter& w, const fs::path& path, const char* fourcc, double fps, int n) {
  try {
    return w.open(path.string(), cv::VideoWriter::fourcc(fourcc[0], fourcc[1], fourcc[2], fourcc[3]), fps,
                  cv::Size(n, n), true);
  } catch (const cv::Exception&) {
    return false;
  }
}

}  // namespace

cv::Mat composite_frame(const atlas::LoadedAtlas& a, int frame) {
  const atlas::Manifest& m = a.manifest;
  const int n = m.frame_width_px;
  cv::Mat out = pan_background(n);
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

PreviewResult write_preview(const atlas::LoadedAtlas& a, const fs::path& video, int sheet_frames) {
  const atlas::Manifest& m = a.manifest;
  const int n = m.frame_width_px;
  PreviewResult result;
  require_writable_parent(fs::absolute(video));

  // Video: mp4v in the .mp4 asked for; Motion-JPEG .avi if this OpenCV cannot encode mp4v.
  struct Choice {
    const char* fourcc;
    fs::path path;
  };
  fs::path avi = video;
  avi.replace_extension(".avi");
  for (const Choice& choice : {Choice{"mp4v", video}, Choice{"MJPG", avi}}) {
    const std::string ext = choice.path.extension().string();
    StagedPath staged(fs::absolute(choice.path), ".partial" + ext);
    cv::VideoWriter writer;
    if (!open_writer(writer, staged.temp(), choice.fourcc, m.fps, n)) continue;
    for (int f = 0; f < m.frame_count; ++f) writer.write(composite_frame(a, f));
    writer.release();
    std::error_code ec;
    if (!fs::is_regular_file(staged.temp(), ec) || fs::file_size(staged.temp(), ec) == 0) continue;
    staged.commit();
    result.video = choice.path;
    result.codec = choice.fourcc;
    break;
  }
  if (result.video.empty()) {
    result.warning = "warning: no video codec available (tried mp4v and MJPG); only the contact sheet was written";
  } else if (result.codec != "mp4v") {
    result.warning = "warning: this OpenCV cannot encode mp4v; wrote Motion-JPEG to " + result.video.string() +
                     " instead";
  }

  // Contact sheet: evenly spaced frames, 4 per row, each labelled with its frame index.
  const int k = std::clamp(sheet_frames, 1, m.frame_count);
  const int cols = std::min(4, k);
  const int rows = (k + cols - 1) / cols;
  cv::Mat sheet(rows * n, cols * n, CV_8UC3, cv::Scalar(0, 0, 0));
  for (int i = 0; i < k; ++i) {
    const int f = k == 1 ? 0 : static_cast<int>(std::lround(static_cast<double>(i) * (m.frame_count - 1) / (k - 1)));
    cv::Mat tile = sheet(cv::Rect((i % cols) * n, (i / cols) * n, n, n));
    composite_frame(a, f).copyTo(tile);
    const double scale = std::max(0.3, n / 512.0);
    cv::putText(tile, "frame " + std::to_string(f), cv::Point(4, static_cast<int>(18 * scale) + 2),
                cv::FONT_HERSHEY_SIMPLEX, 0.5 * scale, cv::Scalar(230, 230, 230), 1, cv::LINE_AA);
  }
  result.contact_sheet = contact_sheet_path_for(video);
  bool ok = false;
  try {
    ok = cv::imwrite(result.contact_sheet.string(), sheet);
  } catch (const cv::Exception&) {
    ok = false;
  }
  if (!ok) fail_io(result.contact_sheet.string(), "cannot write the contact sheet", "check free space and permissions");
  return result;
}

}  // namespace np::render
