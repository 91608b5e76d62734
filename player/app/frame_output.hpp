#pragma once
/// \file frame_output.hpp
/// Where `--headless --out` puts rendered frames: a directory of PNGs (frame_00000.png, ...) or
/// one video (a path ending in .mp4/.avi/.mkv, through OpenCV's VideoWriter): H.264 in .mp4/.mkv
/// where this OpenCV can encode it, else MPEG-4 Part 2 with a notice; Motion-JPEG in .avi (the
/// choice is atlas/video_writer.hpp's, shared with the bake's preview). Both are written under a
/// hidden staging name (`.NAME.partial`, `.NAME.partial.mp4`) and renamed into place by `finish`
/// once complete (a video only after `video_file_problem` found it whole), so a full disk, an
/// error or Ctrl-C never leaves frames or a truncated video under the final name.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace cv {
class VideoWriter;
}
namespace np {
class StagedPath;
}

namespace np::app {

class FrameOutput {
 public:
  /// Prepares `path` for `width_px` x `height_px` frames at `fps`. Throws np::UserError (exit 3)
  /// if it cannot be created, or if no codec for a video's extension opens; exit 2 if `path` is
  /// an existing directory holding anything but frame_*.png (it is replaced whole).
  FrameOutput(std::filesystem::path path, int width_px, int height_px, double fps);
  ~FrameOutput();
  FrameOutput(const FrameOutput&) = delete;
  FrameOutput& operator=(const FrameOutput&) = delete;

  /// Writes one RGBA8 frame, top row first. Throws np::UserError (exit 3) on a write failure.
  void write(const std::vector<std::uint8_t>& rgba);
  /// Checks the video and renames the output into place. Throws np::UserError (exit 3) naming
  /// the output, leaving nothing under its name, when the video is truncated or empty.
  void finish();
  bool is_video() const { return video_ != nullptr; }
  const std::filesystem::path& path() const { return path_; }
  int frames_written() const { return frames_; }
  /// The video's codec, e.g. "H.264 (avc1)"; "" for a PNG directory.
  const std::string& codec() const { return codec_; }
  /// One line ("warning: ...") when the video fell back from the best codec for its extension, else "".
  const std::string& notice() const { return notice_; }

  /// True when `path` names a video file rather than a PNG directory.
  static bool names_video(const std::filesystem::path& path);

 private:
  std::filesystem::path path_;
  std::unique_ptr<StagedPath> staged_;
  int width_;
  int height_;
  int frames_ = 0;
  std::unique_ptr<cv::VideoWriter> video_;
  std::string codec_;
  std::string notice_;
  bool finished_ = false;
};

}  // namespace np::app
