#pragma once
/// \file video_writer.hpp
/// The codec choice both programs make when they write a video (`bake render --preview` and the
/// player's `--headless --out FILE.mp4`): H.264 where this OpenCV/FFmpeg can encode it, because
/// browsers, phones and slide decks play it; MPEG-4 Part 2 ("mp4v") only as a fallback, since
/// browsers do not play it. Part of np_atlas_images (which links OpenCV privately); callers hold
/// the cv::VideoWriter and link opencv_videoio themselves.
///
/// Debian 12's OpenCV 4.6 writes H.264 MP4 through FFmpeg (libx264) with fourcc "avc1", and reads
/// it back with CAP_PROP_FOURCC "avc1" (in .mkv: "h264"). Other tags for H.264 ("H264", "X264")
/// are remapped to "avc1" with a warning, and a tag the container cannot hold (e.g. "MJPG" in
/// .mp4) is silently remapped to another codec, so only the native tag of each container is used.

#include <filesystem>
#include <span>
#include <string>

namespace cv {
class VideoWriter;
}

namespace np {

/// A codec as OpenCV's VideoWriter is asked for it, and as a user knows it.
struct VideoCodec {
  const char* fourcc;  ///< four characters, e.g. "avc1"
  const char* name;    ///< e.g. "H.264"
};

/// The codecs worth trying for a video file, best first, from its extension: ".avi" gets
/// Motion-JPEG ("MJPG"); any other (.mp4, .mkv, .mov) H.264 ("avc1") then MPEG-4 Part 2 ("mp4v").
std::span<const VideoCodec> video_codecs_for(const std::filesystem::path& file);

/// "H.264 (avc1)".
std::string describe(const VideoCodec& codec);
/// "H.264 (avc1), MPEG-4 Part 2 (mp4v)".
std::string describe(std::span<const VideoCodec> codecs);

/// Opens `writer` on `file` for `width_px` x `height_px` BGR frames at `fps`, trying `codecs` in
/// order until one opens; returns the index of that codec, or -1 when none does (the writer is
/// then closed). A failed try never throws. OpenCV's own log is silenced during the tries unless
/// OPENCV_LOG_LEVEL is set (FFmpeg may still print a line of its own); the caller reports the
/// outcome, e.g. with `video_fallback_notice`.
int open_video_writer(cv::VideoWriter& writer, const std::filesystem::path& file, std::span<const VideoCodec> codecs,
                      double fps, int width_px, int height_px);

/// Why the finished video `file` is not a complete video, or "" when it looks complete. It must be
/// a non-empty regular file, and an ISO base media file (.mp4, .mov, .m4v, .partial.mp4 ...) must
/// hold a `moov` box among top-level boxes that tile the file exactly: FFmpeg writes that index
/// last, so a full disk loses it first, while OpenCV's writer reports no error at all. Reads
/// only the box headers (no ffprobe needed).
std::string video_file_problem(const std::filesystem::path& file);

/// The one line that says a video fell back: "warning: this OpenCV cannot encode H.264 (avc1);
/// wrote MPEG-4 Part 2 (mp4v) to FILE instead". `failed` are the codecs that did not open, in the
/// order tried; `wrote` is "wrote" or "writing", as the caller's tense needs.
std::string video_fallback_notice(std::span<const VideoCodec> failed, const VideoCodec& used,
                                  const std::filesystem::path& file, const std::string& wrote = "wrote");

}  // namespace np
