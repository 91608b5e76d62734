#include "bake/render/atlas_writer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <thread>

#include "atlas/diagnostics.hpp"
#include "atlas/interrupt.hpp"
#include "atlas/manifest_io.hpp"
#include "atlas/png_file.hpp"
#include "atlas/staged_path.hpp"
#include "bake/render/frame_view.hpp"

namespace fs = std::filesystem;

namespace np::render {
namespace {

std::array<double, 3> frame_centroid(const clip::Clip& clip, int f) {
  if (clip.centroid.size() == static_cast<std::size_t>(clip.frame_count()) * 3) {
    const float* c = &clip.centroid[static_cast<std::size_t>(f) * 3];
    return {c[0], c[1], c[2]};
  }
  std::array<double, 3> c{0.0, 0.0, 0.0};
  const float* p = clip.frame_positions(f);
  const int n = clip.mass_count();
  for (int i = 0; i < n; ++i) {
    for (int d = 0; d < 3; ++d) c[static_cast<std::size_t>(d)] += p[3 * i + d];
  }
  for (double& x : c) x /= std::max(1, n);
  return c;
}

StrandTopology topology_of(const clip::Clip& clip) { return {clip.strand_offsets, clip.diameter_m}; }

}  // namespace

std::string page_file_name(const std::string& layer, int page) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "-%03d.png", page);
  return layer + buf;
}

AtlasLayout plan_layout(int frame_count, int frame_size_px, int max_page_px) {
  AtlasLayout l;
  const int per_side = std::max(1, std::min(max_page_px, atlas::kMaxPagePx) / frame_size_px);
  l.cols = std::min(frame_count, per_side);
  const int rows_needed = (frame_count + l.cols - 1) / l.cols;
  l.rows_full = std::min(rows_needed, per_side);
  l.pages = (frame_count + l.frames_per_page() - 1) / l.frames_per_page();
  return l;
}

double frame_extent_for(const clip::Clip& clip, int frame_size_px) {
  double half = 0.0;  // the farthest strand surface from its frame's centroid, along x or y, m
  for (int f = 0; f < clip.frame_count(); ++f) {
    const auto c = frame_centroid(clip, f);
    const float* p = clip.frame_positions(f);
    for (std::size_t s = 0; s < clip.diameter_m.size(); ++s) {
      const double r = 0.5 * clip.diameter_m[s];
      for (int i = clip.strand_offsets[s]; i < clip.strand_offsets[s + 1]; ++i) {
        half = std::max({half, std::abs(p[3 * i] - c[0]) + r, std::abs(p[3 * i + 1] - c[1]) + r});
      }
    }
  }
  // 1.5 px of margin a side: supersampled edges never reach the border pixel.
  const double fit = 2.0 * half / (1.0 - 3.0 / std::max(frame_size_px, 8));
  return std::max(2.0 * clip.pan_radius_m, fit);
}

double height_scale_for(const clip::Clip& clip) {
  double top = 0.0;
  for (int s = 0; s < clip.strand_count(); ++s) {
    const double r = 0.5 * clip.diameter_m[static_cast<std::size_t>(s)];
    for (int f = 0; f < clip.frame_count(); ++f) {
      const float* p = clip.frame_positions(f);
      for (int i = clip.strand_offsets[static_cast<std::size_t>(s)]; i < clip.strand_offsets[static_cast<std::size_t>(s) + 1]; ++i) {
        top = std::max(top, p[3 * i + 2] + r);
      }
    }
  }
  // Never finer than 1 um per unit, never zero.
  return std::max(top, 65535.0 * 1e-9) / 65535.0;
}

void check_render_inputs(const clip::Clip& clip, const AtlasOptions& o, const std::string& clip_name) {
  const int s = o.frame_size_px;
  if (s <= 0 || s % 2 != 0) {
    fail_input("", "--frame-size", "frame size " + std::to_string(s) + " px is not a positive even number",
               "give an even number of pixels such as " + std::to_string(s <= 0 ? 256 : s + 1));
  }
  if (s > atlas::kMaxPagePx) {
    fail_input("", "--frame-size", "frame size " + std::to_string(s) + " px does not fit a page of at most " +
                                       std::to_string(atlas::kMaxPagePx) + " px",
               "use a frame size of at most " + std::to_string(atlas::kMaxPagePx));
  }
  if (o.max_page_px < s || o.max_page_px > atlas::kMaxPagePx) {
    fail_input("", "--max-page", "page limit " + std::to_string(o.max_page_px) + " px must lie in " + std::to_string(s) +
                                     ".." + std::to_string(atlas::kMaxPagePx) + " (frame size..format limit)",
               "use a page limit of at least the frame size");
  }
  if (o.supersample < 1 || o.supersample > 4) {
    fail_input("", "--supersample", std::to_string(o.supersample) + " is outside 1..4", "use 1, 2, 3 or 4");
  }
  if (clip.frame_count() == 0) {
    fail_input(clip_name, "/frames/time_s", "the clip has no frames", "bake it again with a positive scene.duration_s");
  }
  const int pages = plan_layout(clip.frame_count(), s, o.max_page_px).pages;
  if (pages > atlas::kMaxPages) {
    fail_input(clip_name, "/frames", std::to_string(clip.frame_count()) + " frames of " + std::to_string(s) +
                                         " px need " + std::to_string(pages) + " pages, more than " +
                                         std::to_string(atlas::kMaxPages),
               "use a smaller --frame-size or a shorter clip");
  }
  if (clip.mass_count() == 0 || clip.diameter_m.size() != static_cast<std::size_t>(clip.strand_count())) {
    fail_input(clip_name, "/topology", "the clip has no noodles", "bake it again from a scene with noodles");
  }
  if (!(clip.pan_radius_m > 0.0) || !std::isfinite(clip.pan_radius_m)) {
    fail_input(clip_name, "/pan", "the pan radius is missing or not positive", "bake the clip again with 'bake simulate'");
  }
  if (!(clip.fps > 0.0)) fail_input(clip_name, "/frames", "the clip's fps is not positive", "bake the clip again");
  for (std::size_t i = 0; i < clip.positions.size(); ++i) {
    if (!std::isfinite(clip.positions[i])) {
      const std::size_t per = static_cast<std::size_t>(clip.mass_count()) * 3;
      fail_input(clip_name, "/frames/positions", "frame " + std::to_string(i / per) + " holds a non-finite position",
                 "the simulation blew up; bake it again with a smaller solver.dt_s");
    }
  }
}

AtlasRenderer::AtlasRenderer(const clip::Clip& clip, const bake::RenderSettings& settings, const AtlasOptions& o)
    : clip_(clip),
      options_(o),
      layout_(plan_layout(clip.frame_count(), o.frame_size_px, o.max_page_px)),
      renderer_(settings, topology_of(clip), o.frame_size_px, o.supersample, frame_extent_for(clip, o.frame_size_px),
                height_scale_for(clip)) {
  atlas::Manifest& m = manifest_;
  m.frame_width_px = o.frame_size_px;
  m.frame_height_px = o.frame_size_px;
  m.extent_m = renderer_.extent_m();
  m.height_scale_m = height_scale_for(clip);
  m.fps = clip.fps;
  m.frame_count = clip.frame_count();
  for (int p = 0; p < layout_.pages; ++p) {
    const int first = p * layout_.frames_per_page();
    const int in_page = std::min(layout_.frames_per_page(), m.frame_count - first);
    const int rows = (in_page + layout_.cols - 1) / layout_.cols;
    m.pages.push_back({page_file_name("color", p), page_file_name("normal", p), page_file_name("height", p), first,
                       layout_.cols, rows});
  }
  for (int f = 0; f < m.frame_count; ++f) {
    const auto c = frame_centroid(clip, f);
    m.centroid_uv.push_back(pan_uv(c[0], c[1], m.extent_m));
  }
  m.loop_mode = "pingpong";
  m.transitions = find_transitions(clip, o.transitions);
  m.source_clip = o.source_clip;
  m.source_sha256 = o.source_sha256;
}

void AtlasRenderer::render_frame(int frame, RenderScratch& scratch, const FrameTarget& target) const {
  const auto c = frame_centroid(clip_, frame);
  renderer_.render(clip_.frame_positions(frame), c[0], c[1], scratch, target);
}

void AtlasRenderer::render_page(int page, PageImages& out, std::vector<RenderScratch>& scratch, std::atomic<int>& done,
                                const std::atomic<bool>& stop) const {
  const atlas::Page& p = manifest_.pages[static_cast<std::size_t>(page)];
  const int fs = options_.frame_size_px;
  const int w = p.cols * fs;
  const int h = p.rows * fs;
  out.color.create(h, w, CV_8UC4);
  out.normal.create(h, w, CV_8UC3);
  out.height.create(h, w, CV_16UC1);
  const int first = p.first_frame;
  const int count = std::min(p.cols * p.rows, manifest_.frame_count - first);
  // Slots past the last frame stay empty: transparent, flat normal, zero height.
  for (int k = count; k < p.cols * p.rows; ++k) {
    const cv::Rect r((k % p.cols) * fs, (k / p.cols) * fs, fs, fs);
    out.color(r).setTo(cv::Scalar(0, 0, 0, 0));
    out.normal(r).setTo(cv::Scalar(255, 128, 128));
    out.height(r).setTo(cv::Scalar(0));
  }
  const int threads = std::clamp(options_.threads, 1, std::max(1, count));
  if (scratch.size() < static_cast<std::size_t>(threads)) scratch.resize(static_cast<std::size_t>(threads));
  auto work = [&](int t, int lo, int hi) {
    for (int k = lo; k < hi && !stop.load(std::memory_order_relaxed); ++k) {
      const cv::Rect r((k % p.cols) * fs, (k / p.cols) * fs, fs, fs);
      render_frame(first + k, scratch[static_cast<std::size_t>(t)], FrameTarget{out.color(r), out.normal(r), out.height(r)});
      done.fetch_add(1, std::memory_order_relaxed);
    }
  };
  auto bound = [&](int t) { return static_cast<int>(static_cast<long long>(count) * t / threads); };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work, t, bound(t), bound(t + 1));
  work(0, 0, bound(1));
  for (std::thread& t : pool) t.join();
}

namespace {

void write_png(const fs::path& path, const cv::Mat& img, int compression) {
  const std::string problem = write_png_file(path, img, compression);
  if (!problem.empty())
    fail_io(path.string(), "cannot write the page image: " + problem, "check free space and permissions");
}

}  // namespace

fs::path check_atlas_output(const fs::path& out_dir) {
  fs::path out = fs::absolute(out_dir).lexically_normal();
  if (!out.has_filename()) out = out.parent_path();  // "atlas/" and "." name the directory itself
  require_writable_parent(out);
  std::error_code ec;
  if (fs::exists(out, ec)) {
    if (!fs::is_directory(out, ec)) {
      fail_input(out_dir.string(), "", "exists and is not a directory", "choose another -o or remove the file first");
    }
    if (!fs::is_empty(out, ec) && !fs::is_regular_file(out / atlas::kManifestFile, ec)) {
      fail_input(out_dir.string(), "", "exists and is not an atlas (it has no atlas.json); refusing to replace it",
                 "choose another -o, or remove the directory first");
    }
  }
  return out;
}

atlas::Manifest write_atlas(const clip::Clip& clip, const bake::RenderSettings& settings, const AtlasOptions& options,
                            const fs::path& out_dir, ProgressMode progress_mode) {
  check_render_inputs(clip, options, options.source_clip);
  const fs::path out = check_atlas_output(out_dir);
  const AtlasRenderer renderer(clip, settings, options);
  StagedPath staged(out);
  std::error_code ec;
  fs::remove_all(staged.temp(), ec);
  if (!fs::create_directory(staged.temp(), ec)) {
    fail_io(staged.temp().string(), "cannot create the staging directory: " + ec.message(), "check permissions and free space");
  }
  const atlas::Manifest& m = renderer.manifest();
  Progress progress("render", m.frame_count, progress_mode);
  std::atomic<int> done{0};
  std::atomic<bool> stop{false};
  PageImages page;
  std::vector<RenderScratch> scratch;
  for (int p = 0; p < static_cast<int>(m.pages.size()); ++p) {
    // Render on worker threads; this thread reports progress and watches for Ctrl-C.
    std::thread worker([&] { renderer.render_page(p, page, scratch, done, stop); });
    const int target = std::min(m.frame_count, m.pages[static_cast<std::size_t>(p)].first_frame +
                                                   atlas::page_capacity(m.pages[static_cast<std::size_t>(p)]));
    while (done.load() < target && !stop.load()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      progress.update(done.load());
      if (interrupt_requested()) stop.store(true);
    }
    worker.join();
    if (stop.load() || interrupt_requested()) {
      throw UserError(ExitCode::kInterrupted, Diagnostic{out_dir.string(), 0, 0, "", "interrupted; no atlas was written",
                                                         "run the command again"});
    }
    // The three layers encode independently: one thread each (zlib dominates the write).
    const atlas::Page& pg = m.pages[static_cast<std::size_t>(p)];
    const std::pair<const std::string*, const cv::Mat*> layers[] = {
        {&pg.color, &page.color}, {&pg.normal, &page.normal}, {&pg.height, &page.height}};
    std::exception_ptr failure[3];
    auto encode = [&](int i) {
      try {
        write_png(staged.temp() / *layers[i].first, *layers[i].second, options.png_compression);
      } catch (...) {
        failure[i] = std::current_exception();
      }
    };
    if (options.threads > 1) {
      std::thread a(encode, 1);
      std::thread b(encode, 2);
      encode(0);
      a.join();
      b.join();
    } else {
      for (int i = 0; i < 3; ++i) encode(i);
    }
    for (const auto& f : failure) {
      if (f) std::rethrow_exception(f);
    }
  }
  progress.finish();
  atlas::write_manifest(m, staged.temp());  // last: its presence means the atlas is complete
  staged.commit();
  return m;
}

}  // namespace np::render
