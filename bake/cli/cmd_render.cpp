// `bake render clip.h5 -o ATLASDIR [--frame-size PX] [--preview FILE.mp4]` (bake/render/render_job.hpp).
#include <iostream>
#include <memory>

#include "atlas/exit_codes.hpp"
#include "bake/cli/command.hpp"
#include "bake/render/render_job.hpp"

namespace np::bake {

void add_render_command(CLI::App& app, CommonOptions& common, CommandTable& table) {
  auto job = std::make_shared<render::RenderJob>();
  CLI::App* sub = app.add_subcommand(
      "render",
      "Render a clip (clip.h5) into a looping texture atlas: shaded RGBA colour, normal and height pages "
      "plus atlas.json (docs/atlas-format.md). The atlas appears only when complete.");
  sub->add_option("clip", job->clip, "The clip to render (written by 'bake simulate')")->required();
  sub->add_option("-o,--out", job->out, "Atlas directory to write (replaced whole if it exists)")->required();
  auto frame_size = std::make_shared<int>(0);
  auto supersample = std::make_shared<int>(0);
  CLI::Option* frame_size_opt = sub->add_option(
      "--frame-size", *frame_size, "Side of one square frame in px: positive and even (default: the scene's render.frame_size_px)");
  CLI::Option* supersample_opt =
      sub->add_option("--supersample", *supersample, "n x n samples per pixel, 1..4 (default: the scene's render.supersample)");
  sub->add_option("--threads", job->threads, "Worker threads (default: all; the atlas is identical for any value)");
  sub->add_option("--png-compression", job->png_compression,
                  "zlib level of the PNG pages, 0 (fastest) to 9 (smallest; for shipped atlases)")
      ->capture_default_str();
  sub->add_option("--preview", job->preview,
                  "Also write a preview video here (H.264 where OpenCV can encode it) and a contact sheet PNG next to it");
  sub->add_option("--first-frame", job->first_frame, "First clip frame to render (e.g. to ship only the settled end of a clip)")
      ->capture_default_str();
  auto frame_count = std::make_shared<int>(0);
  CLI::Option* frame_count_opt =
      sub->add_option("--frame-count", *frame_count, "Frames to render from --first-frame (default: to the clip's end)");
  add_common_options(*sub, common);
  table[sub] = [job, &common, frame_size, supersample, frame_size_opt, supersample_opt, frame_count, frame_count_opt] {
    if (frame_count_opt->count() > 0) job->frame_count = *frame_count;
    if (frame_size_opt->count() > 0) job->frame_size_px = *frame_size;
    if (supersample_opt->count() > 0) job->supersample = *supersample;
    render::run_render(*job, common.progress_mode(), common.quiet, std::cout);
    return to_int(ExitCode::kOk);
  };
}

}  // namespace np::bake
