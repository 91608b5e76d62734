// The set file: strict YAML -> SetFile (parse), then every scene loaded and cross-checked
// (load_set). docs/set-format.md is the user-facing reference; keep the two in step.
#include "bake/set/set_file.hpp"

#include <algorithm>
#include <system_error>

#include "atlas/manifest.hpp"
#include "atlas/yaml_strict.hpp"

namespace np::bake {
namespace {

namespace fs = std::filesystem;
using yaml::MapReader;
using yaml::Range;

constexpr const char* kDocs = "see docs/set-format.md";

std::string required_string(MapReader& r, const std::string& key, const std::string& fix) {
  if (!r.has(key)) {
    r.error(key, "required key is missing", fix);
    return {};
  }
  return r.string(key, "");
}

void read_render(MapReader r, SetRenderOptions& o) {
  o.first_frame = static_cast<int>(r.integer("first_frame", 0, 0, atlas::kMaxFrames));
  if (r.has("frame_count")) o.frame_count = static_cast<int>(r.integer("frame_count", 1, 1, atlas::kMaxFrames));
  if (r.has("frame_size_px")) {
    const int px = static_cast<int>(r.integer("frame_size_px", 256, 2, atlas::kMaxPagePx));
    if (px % 2 != 0)
      r.error("frame_size_px", "frame size " + std::to_string(px) + " px is odd",
              "use an even number of pixels such as 256");
    o.frame_size_px = px;
  }
  if (r.has("supersample")) o.supersample = static_cast<int>(r.integer("supersample", 2, 1, 4));
  o.png_compression = static_cast<int>(r.integer("png_compression", o.png_compression, 0, 9));
  r.finish();
}

/// The keys each motion kind takes besides `kind` (docs/set-format.md, clips[].motion).
std::vector<std::string> motion_keys(atlas::MotionKind k) {
  switch (k) {
    case atlas::MotionKind::kRest:
      return {};
    case atlas::MotionKind::kSwing:
      return {"axis", "frequency_hz", "amplitude_m"};
    case atlas::MotionKind::kCircle:
      return {"sense", "frequency_hz", "amplitude_m"};
    case atlas::MotionKind::kJerk:
      return {"axis", "amplitude_m"};
  }
  return {};
}

std::string joined(const std::vector<std::string>& keys) {
  std::string out;
  for (const std::string& k : keys) out += (out.empty() ? "" : ", ") + k;
  return out.empty() ? "no other keys" : out;
}

// A key that exists for another kind is named as such, not as a typo.
void read_motion(MapReader r, atlas::MotionDescriptor& d) {
  if (!r.has("kind")) r.error("kind", "required key is missing", "add 'kind:' with one of rest, swing, circle, jerk");
  const std::string kind = r.has("kind") ? r.choice("kind", "", {"rest", "swing", "circle", "jerk"}) : "";
  const std::optional<atlas::MotionKind> known = atlas::motion_kind_from_string(kind);
  if (!known) {  // reported; the other keys cannot be judged without a kind
    for (const char* k : {"axis", "sense", "frequency_hz", "amplitude_m"}) r.has(k);
    r.finish();
    return;
  }
  d.kind = *known;
  const std::vector<std::string> keys = motion_keys(d.kind);
  const auto takes = [&](const std::string& k) { return std::find(keys.begin(), keys.end(), k) != keys.end(); };
  for (const char* k : {"axis", "sense", "frequency_hz", "amplitude_m"}) {
    if (takes(k) || !r.has(k)) continue;
    r.error(k, "does not apply to a " + kind + " motion", "remove it; a " + kind + " takes " + joined(keys));
  }
  if (takes("axis")) {
    if (!r.has("axis"))
      r.error("axis", "required key is missing", "add 'axis: x' (left-right) or 'axis: y' (forward-back)");
    d.axis = *atlas::motion_axis_from_string(r.choice("axis", "x", {"x", "y"}));
  }
  if (takes("sense")) {
    if (!r.has("sense"))
      r.error("sense", "required key is missing", "add 'sense: ccw' or 'sense: cw' (seen from above)");
    d.sense = *atlas::motion_sense_from_string(r.choice("sense", "ccw", {"ccw", "cw"}));
  }
  if (takes("frequency_hz")) d.frequency_hz = r.required_number("frequency_hz", {0.0, 20.0, true, false});
  if (takes("amplitude_m")) d.amplitude_m = r.required_number("amplitude_m", {0.0, 1.0, true, false});
  r.finish();
}

void read_transitions(MapReader r, render::SetTransitionOptions& o) {
  o.max_cost = r.number("max_cost", o.max_cost, {0.0, 1000.0, true, false});
  o.per_frame = static_cast<int>(r.integer("per_frame", o.per_frame, 1, 16));
  o.per_pair = static_cast<int>(r.integer("per_pair", o.per_pair, 0, 1'000'000));
  o.min_gap_frames = static_cast<int>(r.integer("min_gap_frames", o.min_gap_frames, 0, atlas::kMaxFrames));
  o.velocity_weight_frames = r.number("velocity_weight_frames", o.velocity_weight_frames, Range::between(0.0, 100.0));
  r.finish();
}

SetClipSpec read_clip(MapReader r, const fs::path& base) {
  SetClipSpec c;
  c.where = r.path();
  c.name = required_string(r, "name", "add 'name:' with a clip name of a-z, 0-9, '_' and '-'");
  if (!c.name.empty() && !atlas::is_valid_set_name(c.name)) {
    r.error("name", "'" + c.name + "' is not a clip name",
            "use 1 to 64 characters of a-z, 0-9, '_' and '-' (it names the clip's directory)");
  }
  c.scene = required_string(r, "scene", "add 'scene:' with the clip's scene file, relative to the set file");
  c.scene_path = fs::path(c.scene).is_absolute() ? fs::path(c.scene) : base / c.scene;
  read_render(r.map("render"), c.render);
  if (r.has("motion")) {
    read_motion(r.map("motion"), c.motion);
  } else {
    r.error("motion", "required key is missing", "add 'motion: {kind: rest}' or another motion; " + std::string(kDocs));
  }
  r.finish();
  return c;
}

std::optional<SetFile> parse_document(const yaml::Document& doc, Diagnostics& diag) {
  const std::size_t before = diag.size();
  // yaml_strict refuses an empty or comment-only file; an empty mapping ("{}") is refused here.
  if (!doc.root.IsDefined() || doc.root.IsNull() || (doc.root.IsMap() && doc.root.size() == 0)) {
    diag.add({doc.file, 0, 0, "", "the set file is empty (or only comments)",
              "write a set: 'name:' and 'clips:'; " + std::string(kDocs)});
    return std::nullopt;
  }
  if (!doc.root.IsMap()) {
    diag.add({doc.file, 1, 1, "", "a set file is a mapping with 'name' and 'clips'", kDocs});
    return std::nullopt;
  }
  SetFile s;
  s.file = doc.file;
  s.where = SourceMap::of(doc.root);
  MapReader root(doc.root, doc.file, "", diag);
  s.name = required_string(root, "name", "add 'name:' with a set name of a-z, 0-9, '_' and '-'");
  if (!s.name.empty() && !atlas::is_valid_set_name(s.name)) {
    root.error("name", "'" + s.name + "' is not a set name", "use 1 to 64 characters of a-z, 0-9, '_' and '-'");
  }
  const fs::path base = fs::path(doc.file).parent_path();
  if (!root.has("clips"))
    root.error("clips", "required key is missing", "add 'clips:' with at least one clip; " + std::string(kDocs));
  for (MapReader c : root.maps("clips")) s.clips.push_back(read_clip(c, base));
  if (root.has("clips") && s.clips.empty())
    root.error("clips", "the set has no clips", "list at least one clip under 'clips:'");
  if (s.clips.size() > static_cast<std::size_t>(atlas::kMaxSetClips)) {
    root.error("clips",
               std::to_string(s.clips.size()) + " clips exceed the limit of " + std::to_string(atlas::kMaxSetClips),
               "split the set");
  }
  read_transitions(root.map("transitions"), s.transitions);
  root.finish();
  if (diag.size() != before) return std::nullopt;
  return s;
}

Diagnostic at(const SetFile& s, const std::string& key, std::string message, std::string fix) {
  const SourcePos p = s.where.at(key);
  return Diagnostic{s.file, p.line, p.column, key, std::move(message), std::move(fix)};
}

std::string portion_text(const Scene& sc) {
  return std::to_string(sc.model.noodles.count) + " noodles of " + std::to_string(sc.model.noodles.masses_per_noodle) +
         " masses";
}

// Cross-clip costs compare noodle i with noodle i and frame k with frame l in time, so every
// clip must have the same strands and the same frame rate.
void check_against_first(const LoadedSet& ls, std::size_t i, Diagnostics& diag) {
  const Scene& a = ls.scenes.front();
  const Scene& b = ls.scenes[i];
  const SetClipSpec& c = ls.set.clips[i];
  const std::string first = "clip '" + ls.set.clips.front().name + "' (" + ls.set.clips.front().scene + ")";
  if (a.model.noodles.count != b.model.noodles.count ||
      a.model.noodles.masses_per_noodle != b.model.noodles.masses_per_noodle) {
    diag.add(at(ls.set, c.where + ".scene",
                "scene '" + c.scene + "' has " + portion_text(b) + " but " + first + " has " + portion_text(a) +
                    "; the clips of a set must share one portion",
                "give every clip's scene the same noodles.count and noodles.masses_per_noodle"));
  }
  if (a.model.fps != b.model.fps) {
    diag.add(at(ls.set, c.where + ".scene",
                "scene '" + c.scene + "' records " + std::to_string(b.model.fps) + " fps but " + first + " records " +
                    std::to_string(a.model.fps),
                "give every clip's scene the same scene.fps"));
  }
}

/// The frames clip i's atlas will hold; reports a render range outside the scene's frames.
int atlas_frames(const LoadedSet& ls, std::size_t i, Diagnostics& diag) {
  const SetClipSpec& c = ls.set.clips[i];
  const int total = ls.scenes[i].frame_count();
  if (c.render.first_frame >= total) {
    diag.add(at(ls.set, c.where + ".render.first_frame",
                std::to_string(c.render.first_frame) + " is outside the scene's frames 0.." + std::to_string(total - 1),
                "pick a frame the clip will have"));
    return 0;
  }
  const int count = c.render.frame_count.value_or(total - c.render.first_frame);
  if (c.render.first_frame + count > total) {
    diag.add(at(ls.set, c.where + ".render.frame_count",
                std::to_string(count) + " frames from frame " + std::to_string(c.render.first_frame) +
                    " run past the scene's " + std::to_string(total) + " frames",
                "use at most " + std::to_string(total - c.render.first_frame)));
    return 0;
  }
  return count;
}

bool load_scenes(LoadedSet& ls, Diagnostics& diag) {
  const std::size_t before = diag.size();
  for (std::size_t i = 0; i < ls.set.clips.size(); ++i) {
    const SetClipSpec& c = ls.set.clips[i];
    for (std::size_t j = 0; j < i; ++j) {
      if (ls.set.clips[j].name == c.name) {
        diag.add(at(ls.set, c.where + ".name", "clip name '" + c.name + "' is also " + ls.set.clips[j].where + "'s",
                    "give each clip its own name"));
      }
    }
    std::error_code ec;
    if (!fs::is_regular_file(c.scene_path, ec)) {
      diag.add(at(ls.set, c.where + ".scene",
                  "scene file '" + c.scene + "' does not exist (looked for " + c.scene_path.string() + ")",
                  "give the scene's path relative to the set file"));
      continue;
    }
    Diagnostics scene_diag;
    std::optional<Scene> sc = load_scene(c.scene_path.string(), scene_diag);
    for (const Diagnostic& d : scene_diag.items()) diag.add(d);
    if (!sc) {
      diag.add(at(ls.set, c.where + ".scene",
                  "scene '" + c.scene + "' does not load (" + std::to_string(scene_diag.size()) + " problems above)",
                  "fix the scene; 'bake validate " + c.scene_path.string() + "' lists its problems"));
      continue;
    }
    ls.scenes.push_back(std::move(*sc));
  }
  return diag.size() == before;
}

}  // namespace

std::optional<SetFile> parse_set_text(const std::string& text, const std::string& name, Diagnostics& diag) {
  const std::optional<yaml::Document> doc = yaml::load_string(text, name, diag);
  if (!doc) return std::nullopt;
  return parse_document(*doc, diag);
}

std::optional<SetFile> parse_set_file(const std::string& path, Diagnostics& diag) {
  const std::optional<yaml::Document> doc = yaml::load_file(path, diag);
  if (!doc) return std::nullopt;
  return parse_document(*doc, diag);
}

std::optional<LoadedSet> load_set(const std::string& path, Diagnostics& diag) {
  std::optional<SetFile> parsed = parse_set_file(path, diag);
  if (!parsed) return std::nullopt;
  LoadedSet ls;
  ls.set = std::move(*parsed);
  if (!load_scenes(ls, diag)) return std::nullopt;
  const std::size_t before = diag.size();
  for (std::size_t i = 0; i < ls.scenes.size(); ++i) {
    if (i > 0) check_against_first(ls, i, diag);
    ls.atlas_frames.push_back(atlas_frames(ls, i, diag));
  }
  if (diag.size() != before) return std::nullopt;
  return ls;
}

}  // namespace np::bake
