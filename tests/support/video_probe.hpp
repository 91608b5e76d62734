#pragma once
/// \file video_probe.hpp
/// What a test needs to know about a video file, read back through OpenCV (header only: a test
/// that includes it links opencv_core and opencv_videoio).

#include <filesystem>
#include <ostream>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/videoio.hpp>

namespace np::test {

struct VideoProbe {
  bool opened = false;
  std::string fourcc;      ///< CAP_PROP_FOURCC as four characters: "avc1" for H.264 in .mp4
  int frame_count = -1;    ///< CAP_PROP_FRAME_COUNT (from the container)
  int frames_decoded = 0;  ///< frames read one by one until the end
  int width_px = 0;
  int height_px = 0;

  friend bool operator==(const VideoProbe&, const VideoProbe&) = default;
  /// What a whole H.264 .mp4 of `frames` frames of `w` x `h` px reads back as.
  static VideoProbe h264(int frames, int w, int h) { return {true, "avc1", frames, frames, w, h}; }
};

/// Catch prints a failed comparison with this.
inline std::ostream& operator<<(std::ostream& os, const VideoProbe& p) {
  return os << "{opened " << p.opened << ", fourcc '" << p.fourcc << "', " << p.frame_count << " frames in the container, "
            << p.frames_decoded << " decoded, " << p.width_px << "x" << p.height_px << "}";
}

inline VideoProbe probe_video(const std::filesystem::path& file) {
  VideoProbe p;
  cv::VideoCapture in(file.string());
  p.opened = in.isOpened();
  if (!p.opened) return p;
  const auto tag = static_cast<unsigned>(in.get(cv::CAP_PROP_FOURCC));
  for (int i = 0; i < 4; ++i) p.fourcc += static_cast<char>((tag >> (8 * i)) & 0xff);
  p.frame_count = static_cast<int>(in.get(cv::CAP_PROP_FRAME_COUNT));
  cv::Mat frame;
  while (in.read(frame)) {
    if (p.frames_decoded++ == 0) {
      p.width_px = frame.cols;
      p.height_px = frame.rows;
    }
  }
  return p;
}

}  // namespace np::test
