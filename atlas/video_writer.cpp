#include "atlas/video_writer.hpp"

#include <array>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <system_error>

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

bool is_iso_media(const std::filesystem::path& file) {
  const std::string ext = file.extension().string();
  return ext == ".mp4" || ext == ".mov" || ext == ".m4v";
}

std::uint64_t big_endian(const unsigned char* b, int n) {
  std::uint64_t v = 0;
  for (int i = 0; i < n; ++i) v = (v << 8) | b[i];
  return v;
}

/// Walks the top-level boxes of an ISO base media file (ISO/IEC 14496-12, 4.2: 32-bit size and
/// type, size 1 = a 64-bit size follows, size 0 = to the end of the file).
std::string iso_media_problem(std::ifstream& in, std::uint64_t file_size) {
  std::uint64_t pos = 0;
  bool moov = false;
  while (pos < file_size) {
    unsigned char h[16];
    in.seekg(static_cast<std::streamoff>(pos));
    in.read(reinterpret_cast<char*>(h), 8);
    if (in.gcount() < 8) return "ends inside a box header at byte " + std::to_string(pos) + " (truncated)";
    std::uint64_t size = big_endian(h, 4);
    std::uint64_t header = 8;
    if (size == 1) {
      in.read(reinterpret_cast<char*>(h + 8), 8);
      if (in.gcount() < 8) return "ends inside a box header at byte " + std::to_string(pos) + " (truncated)";
      size = big_endian(h + 8, 8);
      header = 16;
    } else if (size == 0) {
      size = file_size - pos;
    }
    const std::string type(reinterpret_cast<const char*>(h + 4), 4);
    if (size < header || size > file_size - pos) {
      return "box '" + type + "' at byte " + std::to_string(pos) + " runs past the end of the file (truncated)";
    }
    moov = moov || type == "moov";
    pos += size;
  }
  return moov ? "" : "has no 'moov' box, the index a player needs (truncated)";
}

}  // namespace

std::string video_file_problem(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) return "was not written";
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec || size == 0) return "is empty";
  if (!is_iso_media(file)) return "";
  std::ifstream in(file, std::ios::binary);
  if (!in) return "cannot be read back";
  return iso_media_problem(in, size);
}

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
