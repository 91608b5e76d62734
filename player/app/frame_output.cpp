#include "player/app/frame_output.hpp"

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <cstdio>
#include <span>
#include <string>

#include "atlas/diagnostics.hpp"
#include "atlas/png_file.hpp"
#include "atlas/staged_path.hpp"
#include "atlas/video_writer.hpp"

namespace np::app {

bool FrameOutput::names_video(const std::filesystem::path& path) {
  const std::string ext = path.extension().string();
  return ext == ".mp4" || ext == ".avi" || ext == ".mkv";
}

namespace {

/// `--out DIR` is replaced whole when the run ends, so it may only hold a previous run's frames
/// (`--out .` must never replace the working directory).
void require_replaceable_dir(const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::exists(dir, ec)) return;
  if (!std::filesystem::is_directory(dir, ec)) {
    fail_input(dir.string(), "--out", "exists and is not a directory", "choose a new directory or a .mp4/.avi file");
  }
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("frame_", 0) != 0 || e.path().extension() != ".png") {
      fail_input(dir.string(), "--out", "holds files other than frame_*.png, and --out DIR is replaced whole",
                 "choose a new or empty directory");
    }
  }
}

/// The absolute path without a trailing '/', so the staging name is a sibling of the output.
std::filesystem::path normalised(const std::filesystem::path& p) {
  std::filesystem::path n = std::filesystem::absolute(p).lexically_normal();
  return n.has_filename() ? n : n.parent_path();
}

}  // namespace

FrameOutput::FrameOutput(std::filesystem::path path, int width_px, int height_px, double fps)
    : path_(std::move(path)), width_(width_px), height_(height_px) {
  const std::filesystem::path target = normalised(path_);
  if (names_video(path_)) {
    require_writable_parent(target);
    // Keep the extension last so OpenCV picks the right container for the staging file.
    staged_ = std::make_unique<StagedPath>(target, ".partial" + path_.extension().string());
    const std::span<const VideoCodec> codecs = video_codecs_for(path_);
    video_ = std::make_unique<cv::VideoWriter>();
    const int chosen = open_video_writer(*video_, staged_->temp(), codecs, fps, width_px, height_px);
    if (chosen < 0) {
      video_.reset();
      fail_io(path_.string(), "cannot open a video writer for this file (tried " + describe(codecs) + ")",
              "write PNGs instead (--out DIR) or choose .mp4/.avi in a writable directory");
    }
    const auto used = static_cast<std::size_t>(chosen);
    codec_ = describe(codecs[used]);
    if (used > 0) notice_ = video_fallback_notice(codecs.first(used), codecs[used], path_, "writing");
    return;
  }
  require_replaceable_dir(target);
  std::error_code ec;
  std::filesystem::create_directories(target.parent_path(), ec);
  staged_ = std::make_unique<StagedPath>(target);
  staged_->discard();  // a staging directory a killed run left behind
  std::filesystem::create_directory(staged_->temp(), ec);
  if (ec || !std::filesystem::is_directory(staged_->temp())) {
    fail_io(path_.string(), "cannot create the output directory", "choose a writable path for --out");
  }
}

FrameOutput::~FrameOutput() {
  if (video_ != nullptr && !finished_) video_->release();  // before staged_ removes the file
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
    const std::string problem = write_png_file(staged_->temp() / name, bgr);
    if (!problem.empty())
      fail_io((path_ / name).string(), "cannot write the PNG: " + problem, "free space or choose another --out");
  }
  ++frames_;
}

void FrameOutput::finish() {
  if (finished_) return;
  if (video_ != nullptr) {
    video_->release();
    const std::string problem = video_file_problem(staged_->temp());
    if (!problem.empty()) {
      fail_io(path_.string(), "the video written " + problem + ", so it was not kept (disk full?)",
              "free space or choose another --out, then run again");
    }
  }
  staged_->commit();
  finished_ = true;
}

}  // namespace np::app
