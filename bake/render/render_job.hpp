#pragma once
/// \file render_job.hpp
/// `bake render clip.h5 -o ATLASDIR [--frame-size PX] [--preview FILE.mp4]` as a function, so
/// `bake run` can call it too. CLI-level code: it throws np::UserError with DESIGN.md's exit codes.
///
///   1. checks the arguments (frame size positive, even, fits a page) and that ATLASDIR's parent
///      (and the preview's) is writable, before any work;
///   2. reads the clip (np::clip::read_clip: missing, truncated, foreign files are exit 2) and
///      the `render:` section of the scene text it stores;
///   3. renders and writes the atlas, staged and renamed into place (write_atlas);
///   4. with a preview path, reads the atlas back and writes the video + contact sheet.

#include <iosfwd>
#include <optional>
#include <string>

#include "atlas/manifest.hpp"
#include "atlas/progress.hpp"
#include "bake/render/preview.hpp"

namespace np::render {

struct RenderJob {
  std::string clip;         ///< clip.h5 to render
  std::string out;          ///< atlas directory to write (replaced whole if it exists)
  std::optional<int> frame_size_px;  ///< absent: the scene's render.frame_size_px
  std::optional<int> supersample;    ///< absent: the scene's render.supersample
  int threads = 0;          ///< 0: all hardware threads (output is identical for any value)
  std::string preview;      ///< preview video path; "" for none
  int png_compression = 3;  ///< zlib level of the PNG pages, 0..9 (9: smallest files, slowest)
  int first_frame = 0;      ///< first clip frame to render (a shipped atlas may take a part of a clip)
  std::optional<int> frame_count;  ///< frames to render from first_frame; absent: to the clip's end
};

/// What a finished job produced.
struct RenderReport {
  atlas::Manifest manifest;
  PreviewResult preview;  ///< empty paths when no preview was asked for
  double wall_s = 0.0;
};

/// Runs the job; progress per `progress`, a short summary on `summary` unless `quiet`, warnings
/// on std::cerr. Throws np::UserError on any failure, leaving no partial atlas.
RenderReport run_render(const RenderJob& job, ProgressMode progress, bool quiet, std::ostream& summary);

}  // namespace np::render
