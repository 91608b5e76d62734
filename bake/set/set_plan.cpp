// Deciding what a clip of a set needs from the files in its directory (bake/set/set_plan.hpp).
#include "bake/set/set_plan.hpp"

#include <optional>

#include "atlas/diagnostics.hpp"
#include "atlas/manifest_io.hpp"
#include "atlas/staged_path.hpp"
#include "bake/clip/clip_io.hpp"
#include "bake/render/sha256.hpp"
#include "bake/set/set_state.hpp"

namespace np::bake {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// Looks at a partial clip.h5: resumable when it holds this scene, else it is removed.
void plan_resume(const fs::path& clip_path, const Scene& scene, bool tidy, ClipPlan& plan) {
  const fs::path partial = StagedPath::staging_path_for(clip_path);
  std::error_code ec;
  plan.partial = fs::exists(partial, ec);
  if (!plan.partial || !tidy) return;
  try {
    const clip::PartialClip p = clip::read_partial_clip(partial);
    plan.resume = p.header.scene_yaml == scene.text;
    plan.resume_frame = p.checkpoint.frame_count;
  } catch (const UserError&) {
    plan.resume = false;
  }
  if (!plan.resume) {
    fs::remove(partial, ec);  // another scene's (or a damaged) partial bake
    plan.partial = false;
  }
}

/// The atlas half of the plan, for a clip whose clip.h5 is complete and of this scene.
void plan_render(const fs::path& dir, const SetClipSpec& c, const Scene& scene, int frames, ClipPlan& plan) {
  Diagnostics diag;
  const std::optional<atlas::Manifest> m = atlas::read_manifest(dir / "atlas", diag);
  const std::optional<json> stamp = read_json_object(dir / kRenderStampFile);
  if (!m) {
    plan.reason = "no atlas yet";
  } else if (m->source_sha256 != render::sha256_file(dir / "clip.h5")) {
    plan.reason = "the atlas is of another clip.h5";
  } else if (!stamp || *stamp != render_stamp(c, scene, frames)) {
    plan.reason = "the render options changed";
  } else {
    plan.work = Work::kNone;
    plan.reason = "complete";
  }
}

}  // namespace

json render_stamp(const SetClipSpec& c, const Scene& scene, int frames) {
  return json{{"first_frame", c.render.first_frame},
              {"frame_count", frames},
              {"frame_size_px", c.render.frame_size_px.value_or(scene.render.frame_size_px)},
              {"supersample", c.render.supersample.value_or(scene.render.supersample)},
              {"png_compression", c.render.png_compression}};
}

ClipPlan plan_clip(const fs::path& dir, const SetClipSpec& c, const Scene& scene, int frames, bool tidy) {
  ClipPlan plan;
  const fs::path clip_path = dir / "clip.h5";
  std::error_code ec;
  if (!fs::exists(clip_path, ec)) {
    plan.reason = "not baked yet";
  } else {
    try {
      plan.work = clip::read_clip_scene(clip_path.string()) == scene.text ? Work::kRender : Work::kSimulate;
      plan.reason = plan.work == Work::kSimulate ? "the scene changed" : "";
    } catch (const UserError&) {
      plan.reason = "clip.h5 is incomplete";
    }
  }
  if (plan.work == Work::kSimulate) {
    plan_resume(clip_path, scene, tidy, plan);
    return plan;
  }
  plan_render(dir, c, scene, frames, plan);
  return plan;
}

}  // namespace np::bake
