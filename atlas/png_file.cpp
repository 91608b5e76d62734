#include "atlas/png_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <system_error>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

namespace np {
namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

std::string errno_text(int err) { return err != 0 ? std::strerror(err) : "write failed"; }

// Writes every byte and closes the file, reporting the first error (fclose flushes the last block,
// which is where a full disk usually shows).
std::string write_bytes(const std::filesystem::path& path, const std::vector<unsigned char>& bytes) {
  std::unique_ptr<std::FILE, FileCloser> f(std::fopen(path.c_str(), "wb"));
  if (!f) return errno_text(errno);
  errno = 0;
  if (std::fwrite(bytes.data(), 1, bytes.size(), f.get()) != bytes.size()) return errno_text(errno);
  errno = 0;
  const int rc = std::fclose(f.release());
  if (rc != 0) return errno_text(errno);
  return "";
}

}  // namespace

std::string write_png_file(const std::filesystem::path& path, const cv::Mat& image, int compression) {
  std::vector<unsigned char> bytes;
  try {
    if (!cv::imencode(".png", image, bytes, {cv::IMWRITE_PNG_COMPRESSION, compression})) return "PNG encoding failed";
  } catch (const cv::Exception&) {
    return "PNG encoding failed";
  }
  std::string problem = write_bytes(path, bytes);
  if (!problem.empty()) {
    std::error_code ec;
    std::filesystem::remove(path, ec);
  }
  return problem;
}

}  // namespace np
