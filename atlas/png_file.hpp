#pragma once
/// \file png_file.hpp
/// Writes an image as a PNG file with the error in our words. cv::imwrite lets libpng print its
/// own line ("libpng error: Write Error") when the disk fills and gives back only `false`; here
/// the image is encoded in memory and the bytes are written by us, so a failure is one errno
/// reason the caller turns into its one-line error. Part of np_atlas_images (which links OpenCV
/// privately); callers hold the cv::Mat and link opencv_core themselves.

#include <filesystem>
#include <string>

namespace cv {
class Mat;
}

namespace np {

/// Writes `image` (8-bit, 1, 3 or 4 channels, OpenCV's BGR order) to `path` as a PNG at zlib
/// `compression` 0..9. Returns "" on success, else why it failed (e.g. "No space left on
/// device"); a failed write leaves no file at `path`.
std::string write_png_file(const std::filesystem::path& path, const cv::Mat& image, int compression = 3);

}  // namespace np
