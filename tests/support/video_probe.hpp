#pragma once
/// \file video_probe.hpp
/// What a test needs to know about a video file, read back through OpenCV (header only: a test
/// that includes it links opencv_core and opencv_videoio).

#include <filesystem>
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
};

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
