#pragma once
/// \file set_plan.hpp
/// What each clip of a set needs before any work: nothing (complete), a render (its clip.h5 is
/// complete but the atlas is missing or stale) or a simulation (no clip.h5, or one of another
/// scene; resumable when a partial clip.h5 of the same scene is there). Shared by the local
/// bake, the Slurm submission (which clips become array tasks) and `bake set --status`.

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "bake/scene/scene.hpp"
#include "bake/set/set_file.hpp"

namespace np::bake {

enum class Work { kNone, kRender, kSimulate };

/// What one clip needs.
struct ClipPlan {
  Work work = Work::kSimulate;
  bool partial = false;  ///< a partial clip.h5 (a checkpoint) is there
  bool resume = false;   ///< ... and it holds this scene (checked only when tidying)
  long long resume_frame = 0;
  std::string reason;  ///< why it is (not) baked, for progress and status lines
};

/// The file holding the render options an atlas was made with.
inline constexpr const char* kRenderStampFile = "render.json";

/// The render options of `c` resolved against `scene` (what render.json holds).
nlohmann::json render_stamp(const SetClipSpec& c, const Scene& scene, int frames);

/// Plans the clip in `dir`. With `tidy`, a partial clip.h5 is opened to see whether it can be
/// resumed and removed when it holds another scene; without, nothing is opened for writing
/// (a bake elsewhere may be writing it) and `partial` only says that one is there.
ClipPlan plan_clip(const std::filesystem::path& dir, const SetClipSpec& c, const Scene& scene, int frames, bool tidy);

}  // namespace np::bake
