#include "atlas/video_writer.hpp"

#include <array>
#include <cstdlib>

#include <opencv2/core/utils/logger.hpp>
#include <opencv2/videoio.hpp>

namespace np {
namespace {

constexpr std::array<VideoCodec, 2> kMp4Codecs{{{"avc1", "H.264"}, {"mp4v", "MPEG-4 Part 2"}}};
constexpr std::array<VideoCodec, 1> kAviCodecs{{{"MJPG", "Motion-JPEG"}}};

bool try_open(cv::VideoWriter& writer, const std::filesystem::path& file, const VideoCodec& codec, double fps, int width_px,
              int height_px) {
  const char* f = codec.fourcc;
  try {
    // A backend that cannot encode the codec may report false, or throw (GStreamer asserts).
    if (writer.open(file.string(), cv::VideoWriter::fourcc(f[0], f[1], f[2], f[3]), fps, cv::Size(width_px, height_px),
                    true)) {
      return true;
    }
  } catch (const cv::Exception&) {
  }
  writer.release();
  return false;
}

}  // namespace

std::span<const VideoCodec> video_codecs_for(const std::filesystem::path& file) {
  if (file.extension() == ".avi") return kAviCodecs;
  return kMp4Codecs;
}

std::string describe(const VideoCodec& codec) { return std::string(codec.name) + " (" + codec.fourcc + ")"; }

std::string describe(std::span<const VideoCodec> codecs) {
  std::string s;
  for (const VideoCodec& c : codecs) s += (s.empty() ? "" : ", ") + describe(c);
  return s;
}

int open_video_writer(cv::VideoWriter& writer, const std::filesystem::path& file, std::span<const VideoCodec> codecs,
                      double fps, int width_px, int height_px) {
  // The backends' warnings for a codec they lack are noise when the next codec works; the caller
  // prints one line instead. A user who set OPENCV_LOG_LEVEL to look closer keeps the full log.
  namespace logging = cv::utils::logging;
  const bool quiet = std::getenv("OPENCV_LOG_LEVEL") == nullptr;
  const logging::LogLevel before = quiet ? logging::setLogLevel(logging::LOG_LEVEL_SILENT) : logging::getLogLevel();
  int opened = -1;
  for (std::size_t i = 0; i < codecs.size() && opened < 0; ++i) {
    if (try_open(writer, file, codecs[i], fps, width_px, height_px)) opened = static_cast<int>(i);
  }
  if (quiet) logging::setLogLevel(before);
  return opened;
}

std::string video_fallback_notice(std::span<const VideoCodec> failed, const VideoCodec& used,
                                  const std::filesystem::path& file, const std::string& wrote) {
  return "warning: this OpenCV cannot encode " + describe(failed) + "; " + wrote + " " + describe(used) + " to " +
         file.string() + " instead";
}

}  // namespace np
