#include "atlas/manifest_images.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <mutex>

#include <opencv2/core.hpp>
#include <opencv2/core/utils/logger.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "atlas/diagnostics.hpp"
#include "atlas/interrupt.hpp"

namespace fs = std::filesystem;

namespace np::atlas {
namespace {

[[noreturn]] void fail_page(const fs::path& path, const std::string& message) {
  fail_input(path.string(), "", message, "the atlas is damaged: rebake it with 'bake render'");
}

/// The layout a page layer must have, as its PNG header states it.
struct PageLayout {
  int channels;    // decoded channels
  int depth;       // CV_8U or CV_16U
  int bit_depth;   // PNG IHDR bit depth
  int color_type;  // PNG IHDR colour type: 6 RGBA, 2 RGB, 0 grey
};
constexpr PageLayout kColorLayout{4, CV_8U, 8, 6};
constexpr PageLayout kNormalLayout{3, CV_8U, 8, 2};
constexpr PageLayout kHeightLayout{1, CV_16U, 16, 0};

std::uint32_t big_endian32(const unsigned char* b) {
  return (std::uint32_t{b[0]} << 24) | (std::uint32_t{b[1]} << 16) | (std::uint32_t{b[2]} << 8) | b[3];
}

/// Checks `path`'s PNG signature and IHDR chunk (always the first chunk, PNG spec 5.6) against
/// `size` and `layout`, reading 26 bytes: a page's size is known before a pixel is decoded.
void check_png_header(const fs::path& path, const PageSize& size, const PageLayout& layout) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail_io(path.string(), "exists but cannot be read", "check the page file's permissions");
  std::array<unsigned char, 26> b{};
  in.read(reinterpret_cast<char*>(b.data()), b.size());
  constexpr unsigned char kSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (in.gcount() < 8 || std::memcmp(b.data(), kSignature, 8) != 0) fail_page(path, "is not a PNG file (pages must be PNG)");
  if (in.gcount() < 26 || std::memcmp(b.data() + 12, "IHDR", 4) != 0) fail_page(path, "is a PNG file with no header chunk");
  const std::uint32_t w = big_endian32(b.data() + 16);
  const std::uint32_t h = big_endian32(b.data() + 20);
  if (w != static_cast<std::uint32_t>(size.width_px) || h != static_cast<std::uint32_t>(size.height_px)) {
    fail_page(path, "is " + std::to_string(w) + "x" + std::to_string(h) + " px but the manifest says " +
                        std::to_string(size.width_px) + "x" + std::to_string(size.height_px));
  }
  if (b[24] != layout.bit_depth || b[25] != layout.color_type) {
    fail_page(path, "is a PNG of bit depth " + std::to_string(b[24]) + " and colour type " + std::to_string(b[25]) +
                        "; expected " + std::to_string(layout.bit_depth) + " and " + std::to_string(layout.color_type));
  }
}

/// Sends fd 2 to /dev/null while it lives. libpng prints its own "libpng error: ..." lines from
/// inside OpenCV's decoder (no hook reaches it through OpenCV), and load_atlas reports the problem
/// in one line of its own.
class QuietStderr {
 public:
  QuietStderr() {
    std::fflush(stderr);
    saved_ = ::dup(2);
    const int null_fd = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
    if (saved_ >= 0 && null_fd >= 0) ::dup2(null_fd, 2);
    if (null_fd >= 0) ::close(null_fd);
  }
  ~QuietStderr() {
    if (saved_ < 0) return;
    std::fflush(stderr);
    ::dup2(saved_, 2);
    ::close(saved_);
  }
  QuietStderr(const QuietStderr&) = delete;
  QuietStderr& operator=(const QuietStderr&) = delete;

 private:
  int saved_ = -1;
};

/// Decodes one page whose header check_png_header accepted; returns it in file channel order.
cv::Mat read_page(const fs::path& path, const PageSize& size, const PageLayout& layout) {
  static std::once_flag quiet_once;
  std::call_once(quiet_once, [] { cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT); });
  cv::Mat img;
  {
    const QuietStderr quiet;
    img = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  }
  if (img.empty()) fail_page(path, "cannot be decoded as a PNG image (truncated or corrupt)");
  if (img.cols != size.width_px || img.rows != size.height_px || img.channels() != layout.channels ||
      img.depth() != layout.depth) {
    fail_page(path, "decodes to an image that disagrees with its PNG header");
  }
  return img;
}

template <typename T>
void copy_mat(const cv::Mat& m, std::vector<T>& out) {
  out.resize(m.total() * m.channels());
  const std::size_t row_bytes = static_cast<std::size_t>(m.cols) * m.elemSize();
  for (int y = 0; y < m.rows; ++y) {
    std::memcpy(reinterpret_cast<std::uint8_t*>(out.data()) + y * row_bytes, m.ptr(y), row_bytes);
  }
}

}  // namespace

std::uint64_t decoded_bytes(const Manifest& m) {
  std::uint64_t total = 0;
  for (const Page& p : m.pages) {
    const PageSize size = page_size(m, p);
    total += std::uint64_t{9} * static_cast<std::uint64_t>(size.width_px) * static_cast<std::uint64_t>(size.height_px);
  }
  return total;
}

LoadedAtlas load_atlas(const fs::path& dir_or_file) {
  LoadedAtlas a;
  a.dir = atlas_dir_of(dir_or_file);
  a.manifest = load_manifest(a.dir);
  const std::uint64_t bytes = decoded_bytes(a.manifest);
  if (bytes > kMaxDecodedBytes) {
    fail_input((a.dir / kManifestFile).string(), "pages",
               "the pages decode to " + std::to_string(bytes >> 20) + " MiB, more than the " +
                   std::to_string(kMaxDecodedBytes >> 20) + " MiB an atlas may take",
               "render fewer frames or a smaller --frame-size");
  }
  // Every header before any decoding: a bad last page costs no decoded first pages.
  for (const Page& p : a.manifest.pages) {
    const PageSize size = page_size(a.manifest, p);
    check_png_header(a.dir / p.color, size, kColorLayout);
    check_png_header(a.dir / p.normal, size, kNormalLayout);
    check_png_header(a.dir / p.height, size, kHeightLayout);
  }
  a.pages.reserve(a.manifest.pages.size());
  for (const Page& p : a.manifest.pages) {
    throw_if_interrupted("loading an atlas");  // a page decodes in well under a second
    const PageSize size = page_size(a.manifest, p);
    LayerImages page;
    page.width_px = size.width_px;
    page.height_px = size.height_px;
    cv::Mat color = read_page(a.dir / p.color, size, kColorLayout);
    cv::cvtColor(color, color, cv::COLOR_BGRA2RGBA);
    copy_mat(color, page.color);
    cv::Mat normal = read_page(a.dir / p.normal, size, kNormalLayout);
    cv::cvtColor(normal, normal, cv::COLOR_BGR2RGB);
    copy_mat(normal, page.normal);
    copy_mat(read_page(a.dir / p.height, size, kHeightLayout), page.height);
    a.pages.push_back(std::move(page));
  }
  return a;
}

LayerImages copy_frame(const LoadedAtlas& atlas, int frame) {
  const FrameRect r = frame_rect(atlas.manifest, frame);
  const LayerImages& page = atlas.pages[static_cast<std::size_t>(r.page)];
  LayerImages f;
  f.width_px = r.width_px;
  f.height_px = r.height_px;
  f.color.resize(static_cast<std::size_t>(r.width_px) * r.height_px * 4);
  f.normal.resize(static_cast<std::size_t>(r.width_px) * r.height_px * 3);
  f.height.resize(static_cast<std::size_t>(r.width_px) * r.height_px);
  for (int y = 0; y < r.height_px; ++y) {
    const std::size_t src = static_cast<std::size_t>(r.y_px + y) * page.width_px + r.x_px;
    const std::size_t dst = static_cast<std::size_t>(y) * r.width_px;
    std::memcpy(&f.color[dst * 4], &page.color[src * 4], static_cast<std::size_t>(r.width_px) * 4);
    std::memcpy(&f.normal[dst * 3], &page.normal[src * 3], static_cast<std::size_t>(r.width_px) * 3);
    std::memcpy(&f.height[dst], &page.height[src], static_cast<std::size_t>(r.width_px) * sizeof(std::uint16_t));
  }
  return f;
}

}  // namespace np::atlas
