#include "player/app/frame_output.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <cstdio>
#include <span>
#include <string>

#include "atlas/diagnostics.hpp"
#include "atlas/staged_path.hpp"
#include "atlas/video_writer.hpp"

namespace np::app {

bool FrameOutput::names_video(const std::filesystem::path& path) {
  const std::string ext = path.extension().string();
  return ext == ".mp4" || ext == ".avi" || ext == ".mkv";
}

FrameOutput::FrameOutput(std::filesystem::path path, int width_px, int height_px, double fps)
    : path_(std::move(path)), width_(width_px), height_(height_px) {
  if (names_video(path_)) {
    require_writable_parent(path_);
    // Keep the extension last so OpenCV picks the right container for the staging file.
    temp_ = StagedPath::staging_path_for(path_, ".partial" + path_.extension().string());
    const std::span<const VideoCodec> codecs = video_codecs_for(path_);
    video_ = std::make_unique<cv::VideoWriter>();
    const int chosen = open_video_writer(*video_, temp_, codecs, fps, width_px, height_px);
    if (chosen < 0) {
      video_.reset();
      std::error_code ec;
      std::filesystem::remove(temp_, ec);
      fail_io(path_.string(), "cannot open a video writer for this file (tried " + describe(codecs) + ")",
              "write PNGs instead (--out DIR) or choose .mp4/.avi in a writable directory");
    }
    const auto used = static_cast<std::size_t>(chosen);
    codec_ = describe(codecs[used]);
    if (used > 0) notice_ = video_fallback_notice(codecs.first(used), codecs[used], path_, "writing");
    return;
  }
  std::error_code ec;
  std::filesystem::create_directories(path_, ec);
  if (ec || !std::filesystem::is_directory(path_)) {
    fail_io(path_.string(), "cannot create the output directory", "choose a writable path for --out");
  }
}

FrameOutput::~FrameOutput() {
  if (video_ != nullptr && !finished_) {
    video_->release();
    std::error_code ec;
    std::filesystem::remove(temp_, ec);
  }
}

void FrameOutput::write(const std::vector<std::uint8_t>& rgba) {
  const cv::Mat in(height_, width_, CV_8UC4, const_cast<std::uint8_t*>(rgba.data()));
  cv::Mat bgr;
  cv::cvtColor(in, bgr, cv::COLOR_RGBA2BGR);
  if (video_ != nullptr) {
    video_->write(bgr);
  } else {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.png", frames_);
    const std::filesystem::path file = path_ / name;
    bool ok = false;
    try {
      ok = cv::imwrite(file.string(), bgr);
    } catch (const cv::Exception&) {
      ok = false;
    }
    if (!ok) fail_io(file.string(), "cannot write the PNG (disk full?)", "free space or choose another --out");
  }
  ++frames_;
}

void FrameOutput::finish() {
  if (video_ == nullptr || finished_) return;
  video_->release();
  std::error_code ec;
  std::filesystem::rename(temp_, path_, ec);
  if (ec) fail_io(path_.string(), "cannot move the finished video into place: " + ec.message(), "check the directory's permissions");
  finished_ = true;
}

}  // namespace np::app
