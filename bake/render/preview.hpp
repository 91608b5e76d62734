#pragma once
/// \file preview.hpp
/// What a content author looks at before shipping an atlas: a preview video of every frame
/// (OpenCV VideoWriter, H.264 "avc1" in an .mp4 where OpenCV can; atlas/video_writer.hpp) and a
/// contact sheet PNG of evenly spaced frames. Both are made from the atlas as written (read back
/// through np_atlas_images), each frame composited over a drawing of the pan floor at the position
/// its centroid_uv records, so the preview shows what the player will show: the noodles sliding
/// with their centre of gravity.

#include <filesystem>
#include <string>

#include <opencv2/core.hpp>

#include "atlas/manifest_images.hpp"

namespace np::render {

struct PreviewResult {
  std::filesystem::path video;          ///< the video written ("" if none could be)
  std::string codec;                    ///< the fourcc written: "avc1" (H.264), or a fallback ("mp4v", "MJPG")
  std::filesystem::path contact_sheet;  ///< the PNG written
  std::string warning;                  ///< one line when the video fell back or failed, else ""
};

/// Frame `frame` composited over the pan (a frame_size x frame_size BGR image covering the frame's
/// extent around the pan's centre), placed at its recorded centroid. The pan is drawn
/// `pan_diameter_m` wide (0: as wide as the image, for atlases whose extent is the pan).
cv::Mat composite_frame(const atlas::LoadedAtlas& atlas, int frame, double pan_diameter_m = 0.0);

/// The contact sheet's path for a preview video: `<dir>/<stem>-contact-sheet.png`.
std::filesystem::path contact_sheet_path_for(const std::filesystem::path& video);

/// Writes the preview video to `video` (staged and renamed into place) and the contact sheet of
/// `sheet_frames` evenly spaced frames next to it. The codecs are tried in the order of
/// `video_codecs_for(video)` (H.264, then MPEG-4 Part 2), then Motion-JPEG in `<stem>.avi`; a
/// fallback is named in `warning`. If no video can be written at all the contact sheet is still
/// written and `warning` says why. Throws np::UserError (exit 3) if the contact sheet cannot be
/// written. `pan_diameter_m` as in composite_frame.
PreviewResult write_preview(const atlas::LoadedAtlas& atlas, const std::filesystem::path& video, int sheet_frames = 12,
                            double pan_diameter_m = 0.0);

}  // namespace np::render
