#include "player/app/clip_set_loader.hpp"

#include <cmath>

#include "atlas/diagnostics.hpp"
#include "player/app/session_setup.hpp"

namespace np::app {

namespace fs = std::filesystem;

food::Motion to_motion(const atlas::MotionDescriptor& d) {
  food::Motion m;
  m.kind = d.kind == atlas::MotionKind::kSwing    ? food::MotionKind::kSwing
           : d.kind == atlas::MotionKind::kCircle ? food::MotionKind::kCircle
           : d.kind == atlas::MotionKind::kJerk   ? food::MotionKind::kJerk
                                                  : food::MotionKind::kRest;
  m.axis = d.axis == atlas::MotionAxis::kX ? food::MotionAxis::kX
           : d.axis == atlas::MotionAxis::kY ? food::MotionAxis::kY
                                             : food::MotionAxis::kNone;
  m.sense = d.sense == atlas::MotionSense::kCcw ? food::MotionSense::kCcw
            : d.sense == atlas::MotionSense::kCw ? food::MotionSense::kCw
                                                 : food::MotionSense::kNone;
  m.frequency_hz = d.frequency_hz;
  m.amplitude_m = d.amplitude_m;
  return m;
}

namespace {

bool is_set_dir(const fs::path& dir) {
  std::error_code ec;
  return (dir.filename() == atlas::kSetManifestFile && fs::is_regular_file(dir, ec)) ||
         fs::is_regular_file(dir / atlas::kSetManifestFile, ec);
}

// set.json promises each clip's frame count and rate; an atlas that disagrees was re-rendered
// after the set was written, and its transitions would name the wrong frames.
void check_clip_atlas(const fs::path& set_file, int i, const atlas::SetClip& c, const atlas::Manifest& m) {
  const std::string key = "clips[" + std::to_string(i) + "]";
  if (m.frame_count != c.frame_count) {
    fail_input(set_file.string(), key + ".frame_count",
               "set.json says " + std::to_string(c.frame_count) + " frames, its atlas has " + std::to_string(m.frame_count),
               "re-run 'bake set' so the manifest and the atlases agree");
  }
  if (!(std::abs(m.fps - c.fps) <= 1e-9 * std::max(1.0, std::abs(c.fps)))) {
    fail_input(set_file.string(), key + ".fps",
               "set.json says " + std::to_string(c.fps) + " fps, its atlas has " + std::to_string(m.fps),
               "re-run 'bake set' so the manifest and the atlases agree");
  }
}

LoadedClipSet load_set(const fs::path& path) {
  LoadedClipSet out;
  const atlas::SetManifest manifest = atlas::load_set_manifest(path);
  out.dir = path.filename() == atlas::kSetManifestFile ? path.parent_path() : path;
  out.is_set = true;
  out.name = manifest.name;
  const fs::path set_file = out.dir / atlas::kSetManifestFile;
  if (manifest.clips.size() > static_cast<std::size_t>(atlas::kMaxPlayerClips)) {
    fail_input(set_file.string(), "clips",
               std::to_string(manifest.clips.size()) + " clips are more than the " +
                   std::to_string(atlas::kMaxPlayerClips) + " the player keeps on the GPU at once (a sweep?)",
               "play a set of at most " + std::to_string(atlas::kMaxPlayerClips) +
                   " clips, or one clip of a sweep with --atlas SETDIR/<clip>/atlas");
  }
  for (std::size_t i = 0; i < manifest.clips.size(); ++i) {
    const atlas::SetClip& c = manifest.clips[i];
    out.atlases.push_back(atlas::load_atlas(out.dir / c.atlas));
    check_clip_atlas(set_file, static_cast<int>(i), c, out.atlases.back().manifest);
    out.clip_names.push_back(c.name);
    out.spec.clips.push_back(food::ClipSpec{atlas_loop(out.atlases.back().manifest), to_motion(c.motion)});
  }
  for (const atlas::SetTransition& t : manifest.transitions)
    out.spec.transitions.push_back(food::JumpSpec{t.from_clip, t.from_frame, t.to_clip, t.to_frame, t.cost});
  return out;
}

}  // namespace

LoadedClipSet load_clip_set(const fs::path& dir) {
  if (is_set_dir(dir)) return load_set(dir);
  LoadedClipSet out;
  out.dir = dir;
  out.atlases.push_back(atlas::load_atlas(dir));
  out.clip_names.push_back("atlas");
  out.spec.clips.push_back(food::ClipSpec{atlas_loop(out.atlases.back().manifest), food::Motion{}});
  return out;
}

}  // namespace np::app
