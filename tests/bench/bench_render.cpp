// bench_render: wall time of rendering a clip's frames into atlas pages, as CSV on stdout:
//   scene,frames,frame_size_px,supersample,threads,wall_s
// Rows: the paper clip (280 frames, 50 noodles x 6 masses) at 256 px and 512 px with 2x2
// supersampling, a clip with 4x the noodles at 256 px, each with 1 and 2 threads, plus the paper
// clip at 256 px written to disk as a complete atlas (PNG encoding included, scene "...+png").
//
// The paper clip is read from `--clip FILE` (a clip.h5 baked from configs/paper.yaml) when given,
// else built in code (tests/bake/render/clip_fixtures.hpp: a synthetic stirred clip of the same
// size, scene name "paper-synthetic"). An FNV-1a checksum of every rendered page goes to stderr,
// so runs with different thread counts can be compared.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <string>

#include "atlas/diagnostics.hpp"
#include "bake/clip/clip_io.hpp"
#include "bake/render/atlas_writer.hpp"
#include "tests/bake/render/clip_fixtures.hpp"

namespace {

std::uint64_t fnv1a(const cv::Mat& m, std::uint64_t h) {
  for (int y = 0; y < m.rows; ++y) {
    const auto* p = m.ptr<std::uint8_t>(y);
    for (std::size_t i = 0; i < static_cast<std::size_t>(m.cols) * m.elemSize(); ++i) {
      h = (h ^ p[i]) * 1099511628211ull;
    }
  }
  return h;
}

void row(const std::string& scene, const np::clip::Clip& clip, int size, int ss, int threads) {
  np::render::AtlasOptions o;
  o.frame_size_px = size;
  o.supersample = ss;
  o.threads = threads;
  o.transitions.per_frame = 0;  // the table is not part of the render time
  // Timed: building the renderer (manifest, centroids) and rendering every page; the checksum
  // pass over the pages is not.
  double wall = 0.0;
  double cpu = 0.0;
  auto t0 = std::chrono::steady_clock::now();
  std::clock_t c0 = std::clock();
  const np::render::AtlasRenderer r(clip, {}, o);
  std::atomic<int> done{0};
  std::atomic<bool> stop{false};
  std::uint64_t h = 1469598103934665603ull;
  np::render::PageImages page;
  std::vector<np::render::RenderScratch> scratch;
  for (int p = 0; p < static_cast<int>(r.manifest().pages.size()); ++p) {
    if (p > 0) {
      t0 = std::chrono::steady_clock::now();
      c0 = std::clock();
    }
    r.render_page(p, page, scratch, done, stop);
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    cpu += static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
    h = fnv1a(page.height, fnv1a(page.normal, fnv1a(page.color, h)));
  }
  std::printf("%s,%d,%d,%d,%d,%.3f\n", scene.c_str(), clip.frame_count(), size, ss, threads, wall);
  std::fflush(stdout);
  std::fprintf(stderr, "# %s %d px x%d, %d threads: cpu %.3f s, checksum %016llx\n", scene.c_str(), size, ss,
               threads, cpu, static_cast<unsigned long long>(h));
}

void full_atlas_row(const std::string& scene, const np::clip::Clip& clip, int size, int ss, int threads) {
  const auto dir = std::filesystem::temp_directory_path() / "noodlepan-bench-render-atlas";
  np::render::AtlasOptions o;
  o.frame_size_px = size;
  o.supersample = ss;
  o.threads = threads;
  const auto t0 = std::chrono::steady_clock::now();
  np::render::write_atlas(clip, {}, o, dir);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%s+png,%d,%d,%d,%d,%.3f\n", scene.c_str(), clip.frame_count(), size, ss, threads, wall);
  std::fflush(stdout);
  std::filesystem::remove_all(dir);
}

}  // namespace

int main(int argc, char** argv) {
  std::string clip_path;
  bool quick = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--clip" && i + 1 < argc) {
      clip_path = argv[++i];
    } else if (a == "--quick") {
      quick = true;  // one row per scene, 2 threads
    } else {
      std::cerr << "usage: bench_render [--clip paper.h5] [--quick]\n";
      return 2;
    }
  }
  try {
    std::string scene = "paper-synthetic";
    np::clip::Clip paper;
    if (!clip_path.empty()) {
      paper = np::clip::read_clip(clip_path);
      scene = "paper";
    } else {
      paper = np::test::make_stirred_clip(50, 6, 280, 140);
    }
    const np::clip::Clip large = np::test::make_stirred_clip(200, 6, paper.frame_count(), 140);
    std::printf("scene,frames,frame_size_px,supersample,threads,wall_s\n");
    for (int threads : {1, 2}) {
      if (quick && threads == 1) continue;
      row(scene, paper, 256, 2, threads);
      row(scene, paper, 512, 2, threads);
      row("large-synthetic-200", large, 256, 2, threads);
    }
    full_atlas_row(scene, paper, 256, 2, 2);
  } catch (const np::UserError& e) {
    std::cerr << "bench_render: " << e.what() << '\n';
    return static_cast<int>(e.code());
  }
  return 0;
}
