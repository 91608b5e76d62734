#include "bake/render/render_job.hpp"

#include <chrono>
#include <filesystem>
#include <iostream>
#include <thread>
#include <type_traits>

#include <nlohmann/json.hpp>

#include "atlas/diagnostics.hpp"
#include "atlas/manifest_images.hpp"
#include "atlas/staged_path.hpp"
#include "bake/clip/clip_io.hpp"
#include "bake/render/atlas_writer.hpp"
#include "bake/render/sha256.hpp"
#include "bake/scene/render_settings.hpp"

namespace fs = std::filesystem;

namespace np::render {
namespace {

// Drops the clip frames outside [first_frame, first_frame + frame_count) (checked against the clip).
void keep_frames(clip::Clip& c, const RenderJob& job) {
  const int total = c.frame_count();
  const int first = job.first_frame;
  const int count = job.frame_count.value_or(total - first);
  if (first < 0 || first >= total) {
    fail_input(job.clip, "--first-frame", std::to_string(first) + " is outside the clip's frames 0.." + std::to_string(total - 1),
               "pick a frame the clip has");
  }
  if (count < 1 || first + count > total) {
    fail_input(job.clip, "--frame-count", std::to_string(count) + " frames from frame " + std::to_string(first) +
                                              " run past the clip's " + std::to_string(total),
               "use at most " + std::to_string(total - first));
  }
  if (first == 0 && count == total) return;
  const auto cut = [&](auto& v, std::size_t per_frame) {
    using V = std::remove_reference_t<decltype(v)>;
    v = V(v.begin() + static_cast<std::ptrdiff_t>(per_frame * first), v.begin() + static_cast<std::ptrdiff_t>(per_frame * (first + count)));
  };
  const auto per = [total](const auto& v) { return v.size() / static_cast<std::size_t>(total); };
  cut(c.positions, per(c.positions));
  cut(c.tools, per(c.tools));
  cut(c.centroid, per(c.centroid));
  cut(c.pan_pose, per(c.pan_pose));
  cut(c.stats.contacts, per(c.stats.contacts));
  cut(c.stats.kinetic_energy, per(c.stats.kinetic_energy));
  cut(c.stats.max_strain, per(c.stats.max_strain));
  cut(c.stats.interpenetrations, per(c.stats.interpenetrations));
  cut(c.time_s, 1);
}


void check_frame_size(int px) {
  if (px <= 0 || px % 2 != 0) {
    fail_input("", "--frame-size", "frame size " + std::to_string(px) + " px is not a positive even number",
               "give an even number of pixels such as " + std::to_string(px <= 0 ? 256 : px + 1));
  }
  if (px > atlas::kMaxPagePx) {
    fail_input("", "--frame-size", "frame size " + std::to_string(px) + " px does not fit a page of at most " +
                                       std::to_string(atlas::kMaxPagePx) + " px",
               "use a frame size of at most " + std::to_string(atlas::kMaxPagePx));
  }
}

}  // namespace

RenderReport run_render(const RenderJob& job, ProgressMode progress, bool quiet, std::ostream& summary) {
  const auto start = std::chrono::steady_clock::now();
  if (job.frame_size_px) check_frame_size(*job.frame_size_px);
  if (job.supersample && (*job.supersample < 1 || *job.supersample > 4)) {
    fail_input("", "--supersample", std::to_string(*job.supersample) + " is outside 1..4", "use 1, 2, 3 or 4");
  }
  if (job.png_compression < 0 || job.png_compression > 9) {
    fail_input("", "--png-compression", std::to_string(job.png_compression) + " is outside 0..9", "use 0 (fast) to 9 (small)");
  }
  if (job.out.empty()) fail_input("", "-o", "no output directory given", "pass -o ATLASDIR");
  const fs::path out = check_atlas_output(job.out);
  if (!job.preview.empty()) require_writable_parent(fs::absolute(job.preview));

  clip::Clip clip = clip::read_clip(job.clip);
  if (clip.frame_count() == 0) {
    fail_input(job.clip, "/frames/time_s", "the clip has no frames", "bake it again with a positive scene.duration_s");
  }
  keep_frames(clip, job);
  clip.to_pan_frame();  // the atlas shows the noodles as they lie in the pan
  Diagnostics diag;
  const bake::RenderSettings settings = bake::render_settings_from_scene_text(clip.scene_yaml, job.clip, diag);
  if (!diag.empty()) {
    Diagnostic d = diag.items().front();
    d.message = "the scene stored in the clip has a bad render section: " + d.message;
    throw UserError(ExitCode::kBadInput, d);
  }

  AtlasOptions options;
  options.frame_size_px = job.frame_size_px.value_or(settings.frame_size_px);
  options.supersample = job.supersample.value_or(settings.supersample);
  options.threads = job.threads > 0 ? job.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  options.png_compression = job.png_compression;
  options.source_clip = fs::path(job.clip).filename().string();
  options.source_sha256 = sha256_file(job.clip);

  RenderReport report;
  report.manifest = write_atlas(clip, settings, options, out, progress);
  if (!job.preview.empty()) {
    const atlas::LoadedAtlas loaded = atlas::load_atlas(out);
    report.preview = write_preview(loaded, job.preview, 12, 2.0 * clip.pan_radius_m);
    if (!report.preview.warning.empty()) std::cerr << "bake: " << report.preview.warning << '\n';
  }
  report.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const atlas::Manifest& m = report.manifest;
  if (progress == ProgressMode::kJson) {
    nlohmann::json done = {{"event", "done"},
                           {"command", "render"},
                           {"atlas", out.string()},
                           {"frames", m.frame_count},
                           {"frame_size_px", m.frame_width_px},
                           {"pages", m.pages.size()},
                           {"transitions", m.transitions.size()},
                           {"wall_s", report.wall_s}};
    if (!report.preview.video.empty()) done["preview"] = report.preview.video.string();
    if (!report.preview.contact_sheet.empty()) done["contact_sheet"] = report.preview.contact_sheet.string();
    summary << done.dump() << '\n';
  } else if (!quiet) {
    summary << "atlas: " << job.out << ": " << m.frame_count << " frames of " << m.frame_width_px << " px ("
            << options.supersample << "x" << options.supersample << " supersampled) on " << m.pages.size()
            << (m.pages.size() == 1 ? " page" : " pages") << ", " << m.transitions.size() << " transitions, "
            << report.wall_s << " s\n";
    if (!report.preview.video.empty()) summary << "preview: " << report.preview.video.string() << '\n';
    if (!report.preview.contact_sheet.empty()) summary << "contact sheet: " << report.preview.contact_sheet.string() << '\n';
  }
  return report;
}

}  // namespace np::render
