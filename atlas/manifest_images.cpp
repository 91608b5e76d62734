#include "atlas/manifest_images.hpp"

#include <cstring>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "atlas/diagnostics.hpp"

namespace fs = std::filesystem;

namespace np::atlas {
namespace {

[[noreturn]] void fail_page(const fs::path& path, const std::string& message) {
  fail_input(path.string(), "", message, "the atlas is damaged: rebake it with 'bake render'");
}

/// Reads one page file and checks its geometry and pixel type; returns it in file channel order.
cv::Mat read_page(const fs::path& path, const PageSize& size, int channels, int depth) {
  const cv::Mat img = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  if (img.empty()) fail_page(path, "cannot be decoded as an image");
  if (img.cols != size.width_px || img.rows != size.height_px) {
    fail_page(path, "is " + std::to_string(img.cols) + "x" + std::to_string(img.rows) + " px but the manifest says " +
                        std::to_string(size.width_px) + "x" + std::to_string(size.height_px));
  }
  if (img.channels() != channels || img.depth() != depth) {
    fail_page(path, "has " + std::to_string(img.channels()) + " channels of " + (img.depth() == CV_16U ? "16" : "8") +
                        " bits; expected " + std::to_string(channels) + " of " + (depth == CV_16U ? "16" : "8"));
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

LoadedAtlas load_atlas(const fs::path& dir_or_file) {
  LoadedAtlas a;
  a.dir = atlas_dir_of(dir_or_file);
  a.manifest = load_manifest(a.dir);
  a.pages.reserve(a.manifest.pages.size());
  for (const Page& p : a.manifest.pages) {
    const PageSize size = page_size(a.manifest, p);
    LayerImages page;
    page.width_px = size.width_px;
    page.height_px = size.height_px;
    cv::Mat color = read_page(a.dir / p.color, size, 4, CV_8U);
    cv::cvtColor(color, color, cv::COLOR_BGRA2RGBA);
    copy_mat(color, page.color);
    cv::Mat normal = read_page(a.dir / p.normal, size, 3, CV_8U);
    cv::cvtColor(normal, normal, cv::COLOR_BGR2RGB);
    copy_mat(normal, page.normal);
    copy_mat(read_page(a.dir / p.height, size, 1, CV_16U), page.height);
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
