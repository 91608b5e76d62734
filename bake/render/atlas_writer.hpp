#pragma once
/// \file atlas_writer.hpp
/// Renders every frame of a clip and writes the atlas directory (DESIGN.md, docs/atlas-format.md):
/// color-NNN.png, normal-NNN.png, height-NNN.png pages of at most 4096 px per side, then
/// atlas.json last, all inside a hidden staging directory that is renamed into place only when
/// complete (np::StagedPath), so a reader never sees a half-written atlas and a failure or Ctrl-C
/// leaves nothing behind.
///
/// Frames are rendered in parallel: the frames of a page are split into `threads` fixed,
/// contiguous ranges, one per thread, each thread with its own scratch; every frame is an
/// independent pure function of the clip, so the output is identical for any thread count.

#include <atomic>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "atlas/manifest.hpp"
#include "atlas/progress.hpp"
#include "bake/clip/clip.hpp"
#include "bake/render/frame_renderer.hpp"
#include "bake/render/transitions.hpp"
#include "bake/scene/render_settings.hpp"

namespace np::render {

struct AtlasOptions {
  int frame_size_px = 256;     ///< side of one square frame, px (positive, even, <= kMaxPagePx)
  int supersample = 2;         ///< n x n samples per pixel (1..4)
  int threads = 1;             ///< worker threads (>= 1)
  int png_compression = 3;     ///< zlib level for the PNG pages (0..9)
  int max_page_px = atlas::kMaxPagePx;  ///< page side limit, frame_size_px..kMaxPagePx (small GPUs)
  std::string source_clip;     ///< recorded in the manifest (file name of the clip)
  std::string source_sha256;   ///< recorded in the manifest
  TransitionOptions transitions;
};

/// How frames are tiled: `cols` frames per row on every page, `rows_full` rows on a full page.
struct AtlasLayout {
  int cols = 0;
  int rows_full = 0;
  int pages = 0;
  int frames_per_page() const { return cols * rows_full; }
};

/// The tiling for `frame_count` frames of `frame_size_px` (pages at most `max_page_px` per side,
/// as few pages as possible, the last one only as tall as it needs to be).
AtlasLayout plan_layout(int frame_count, int frame_size_px, int max_page_px = atlas::kMaxPagePx);

/// Checks what the user controls before any work: frame size positive, even and small enough for
/// a page; supersample 1..4; the clip has frames, masses, a pan radius and finite positions.
/// Throws np::UserError (exit 2) naming `clip_name` or the option.
void check_render_inputs(const clip::Clip& clip, const AtlasOptions& options, const std::string& clip_name);

/// The three images of one page (OpenCV channel order, see FrameTarget).
struct PageImages {
  cv::Mat color;   ///< CV_8UC4 BGRA
  cv::Mat normal;  ///< CV_8UC3 BGR
  cv::Mat height;  ///< CV_16UC1
};

/// Renders a clip's frames page by page. Holds the configured FrameRenderer.
class AtlasRenderer {
 public:
  AtlasRenderer(const clip::Clip& clip, const bake::RenderSettings& settings, const AtlasOptions& options);

  /// The manifest for this clip (pages, centroids, loop, source), with the transition table.
  const atlas::Manifest& manifest() const { return manifest_; }
  const AtlasLayout& layout() const { return layout_; }
  const FrameRenderer& renderer() const { return renderer_; }

  /// Renders page `page` into `out` (reallocated only when the page size changes, so one
  /// PageImages can be reused for every page). `scratch` holds one RenderScratch per thread and is
  /// grown to `threads` entries; reusing it across pages avoids reallocating the sample buffers.
  /// `done` is incremented once per finished frame (for progress); rendering stops early, leaving
  /// the page incomplete, when `stop` is set.
  void render_page(int page, PageImages& out, std::vector<RenderScratch>& scratch, std::atomic<int>& done,
                   const std::atomic<bool>& stop) const;

  /// Renders frame `frame` alone into `target` (tests, previews).
  void render_frame(int frame, RenderScratch& scratch, const FrameTarget& target) const;

 private:
  const clip::Clip& clip_;
  AtlasOptions options_;
  AtlasLayout layout_;
  atlas::Manifest manifest_;
  FrameRenderer renderer_;
};

/// The side (m) of the square every frame of `clip` covers: the pan's diameter, or more where a
/// frame centred on its pile's centroid (SPEC C3) would otherwise cut a strand at its border, so
/// every strand of every frame lies inside with at least 1.5 empty pixels (of `frame_size_px`)
/// to each border. Frames share one extent so the player maps them all alike.
double frame_extent_for(const clip::Clip& clip, int frame_size_px);

/// Metres per height unit for `clip`: the highest noodle top over the whole clip maps to 65535.
double height_scale_for(const clip::Clip& clip);

/// Checks an atlas output path before any work and returns it absolute and normalised ("atlas/"
/// and "." name the directory itself). Its parent must be writable (else exit 3); an existing
/// path must be an empty directory or an atlas (a directory with atlas.json), which is then
/// replaced whole; anything else is refused (exit 2) so no user directory is ever replaced.
std::filesystem::path check_atlas_output(const std::filesystem::path& out_dir);

/// Renders `clip` and writes the atlas to `out_dir` (staged, renamed into place; an existing
/// atlas there is replaced whole). Reports progress per frame; polls np::interrupt_requested()
/// and throws np::UserError(kInterrupted) leaving nothing behind. Throws np::UserError with exit
/// 3 when a page or the manifest cannot be written. Returns the manifest written.
atlas::Manifest write_atlas(const clip::Clip& clip, const bake::RenderSettings& settings, const AtlasOptions& options,
                            const std::filesystem::path& out_dir, ProgressMode progress = ProgressMode::kNone);

/// File name of page `page`'s layer `layer` ("color", "normal", "height"): e.g. "color-003.png".
std::string page_file_name(const std::string& layer, int page);

}  // namespace np::render
