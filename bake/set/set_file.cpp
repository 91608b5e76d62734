// The set file: strict YAML -> SetFile (parse), then every scene loaded and cross-checked
// (load_set). docs/set-format.md is the user-facing reference; keep the two in step.
#include "bake/set/set_file.hpp"

#include <algorithm>
#include <initializer_list>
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

// The keys a clip and a sweep share: scene, render, motion.
void read_clip_source(MapReader& r, const fs::path& base, const std::string& scene_fix, SetClipSpec& c) {
  c.scene = required_string(r, "scene", scene_fix);
  c.scene_path = fs::path(c.scene).is_absolute() ? fs::path(c.scene) : base / c.scene;
  read_render(r.map("render"), c.render);
  if (r.has("motion")) {
    read_motion(r.map("motion"), c.motion);
  } else {
    r.error("motion", "required key is missing", "add 'motion: {kind: rest}' or another motion; " + std::string(kDocs));
  }
}

SetClipSpec read_clip(MapReader r, const fs::path& base) {
  SetClipSpec c;
  c.where = r.path();
  c.name = required_string(r, "name", "add 'name:' with a clip name of a-z, 0-9, '_' and '-'");
  if (!c.name.empty() && !atlas::is_valid_set_name(c.name)) {
    r.error("name", "'" + c.name + "' is not a clip name",
            "use 1 to 64 characters of a-z, 0-9, '_' and '-' (it names the clip's directory)");
  }
  read_clip_source(r, base, "add 'scene:' with the clip's scene file, relative to the set file", c);
  r.finish();
  return c;
}

SourcePos key_pos(const YAML::Node& map, const std::string& key) {
  for (auto it = map.begin(); it != map.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key)
      return {it->first.Mark().line + 1, it->first.Mark().column + 1};
  }
  return {};
}

// The sweep's own keys here, its grid and cases in expand_sweep; each combination becomes a clip
// with the sweep's scene, render and motion.
void read_sweep(MapReader& root, const yaml::Document& doc, const fs::path& base, SetFile& s) {
  MapReader r = root.map("sweep");
  YAML::Node node(YAML::NodeType::Undefined);
  bool found = false;
  for (auto it = doc.root.begin(); it != doc.root.end() && !found; ++it) {
    found = it->first.IsScalar() && it->first.Scalar() == "sweep";
    if (found) node.reset(it->second);
  }
  if (node.IsNull()) root.error("sweep", "the sweep is empty", "give it 'scene:', 'motion:' and 'grid:' or 'cases:'");
  if (!node.IsMap()) return;  // otherwise reported by root.map
  SetClipSpec t;
  read_clip_source(r, base, "add 'scene:' with the base scene of the sweep, relative to the set file", t);
  const std::string prefix = r.string("name", "");
  if (r.has("name") && !atlas::is_valid_set_name(prefix))
    r.error("name", "'" + prefix + "' is not a clip-name prefix", "use 1 to 64 characters of a-z, 0-9, '_' and '-'");
  r.has("grid");
  r.has("cases");
  r.finish();
  const int room = std::max(0, atlas::kMaxSetClips - static_cast<int>(s.clips.size()));
  s.sweep = expand_sweep(node, key_pos(doc.root, "sweep"), doc.file, prefix, room, r.diagnostics());
  for (std::size_t i = 0; i < s.sweep->points.size(); ++i) {
    const SweepPoint& p = s.sweep->points[i];
    SetClipSpec c = t;
    c.name = p.name;
    c.where = "sweep[" + std::to_string(i) + "]";
    c.sweep_point = static_cast<int>(i);
    for (const SweepOverride& o : p.overrides) c.overrides.emplace_back(o.key, o.text);
    s.clips.push_back(std::move(c));
  }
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
  if (!root.has("clips") && !root.has("sweep")) {
    root.error("clips", "required key is missing",
               "add 'clips:' with at least one clip, or a 'sweep:'; " + std::string(kDocs));
  }
  for (MapReader c : root.maps("clips")) s.clips.push_back(read_clip(c, base));
  if (root.has("clips") && s.clips.empty() && !root.has("sweep"))
    root.error("clips", "the set has no clips", "list at least one clip under 'clips:'");
  if (root.has("sweep")) read_sweep(root, doc, base, s);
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

// A clip's key `sub` ("scene", "render.first_frame"); a sweep clip's is the sweep's, at its place
// or, where not written, at the `sweep` key.
Diagnostic clip_at(const SetFile& s, const SetClipSpec& c, const std::string& sub, std::string message,
                   std::string fix) {
  if (c.sweep_point < 0) return at(s, c.where + "." + sub, std::move(message), std::move(fix));
  const std::string key = "sweep." + sub;
  const SourcePos p = s.where.has(key) ? s.where.at(key) : s.sweep->pos;
  return Diagnostic{s.file, p.line, p.column, key, std::move(message), std::move(fix)};
}

std::string portion_text(const Scene& sc) {
  return std::to_string(sc.model.noodles.count) + " noodles of " + std::to_string(sc.model.noodles.masses_per_noodle) +
         " masses";
}

std::string clip_text(const SetFile& s, const SetClipSpec& c) {
  if (c.sweep_point < 0) return "clip '" + c.name + "' (" + c.scene + ")";
  return "sweep clip '" + c.name + "' (" + sweep_overrides_text(s.sweep->points[c.sweep_point]) + ")";
}

// A set-wide mismatch of clip i (`rest` follows the clip's description): at its override of one
// of `keys` if it has one (a sweep cannot vary them), else at its scene, once for a whole sweep.
void mismatch(const LoadedSet& ls, std::size_t i, std::initializer_list<const char*> keys, const std::string& rest,
              const std::string& fix, Diagnostics& diag) {
  const SetClipSpec& c = ls.set.clips[i];
  std::string list;
  for (const char* k : keys) list += (list.empty() ? "" : " or ") + std::string(k);
  for (const char* k : keys) {
    const SweepOverride* o = c.sweep_point < 0 ? nullptr : sweep_override_of(ls.set.sweep->points[c.sweep_point], k);
    if (o == nullptr) continue;
    const std::string sweep_fix =
        "a sweep cannot vary " + list + ": every clip of a set shares it, so bake one set per value";
    add_once(diag,
             Diagnostic{ls.set.file, o->pos.line, o->pos.column, o->set_key, clip_text(ls.set, c) + rest, sweep_fix});
    return;
  }
  const std::string self = (c.sweep_point < 0 ? "scene '" : "the sweep's scene '") + c.scene + "'";
  add_once(diag, clip_at(ls.set, c, "scene", self + rest, fix));
}

// Cross-clip costs compare noodle i with noodle i and frame k with frame l in time, so every
// clip must have the same strands and the same frame rate.
void check_against_first(const LoadedSet& ls, std::size_t i, Diagnostics& diag) {
  const Scene& a = ls.scenes.front();
  const Scene& b = ls.scenes[i];
  const std::string first = clip_text(ls.set, ls.set.clips.front());
  if (a.model.noodles.count != b.model.noodles.count ||
      a.model.noodles.masses_per_noodle != b.model.noodles.masses_per_noodle) {
    mismatch(ls, i, {"noodles.count", "noodles.masses_per_noodle"},
             " has " + portion_text(b) + " but " + first + " has " + portion_text(a) +
                 "; the clips of a set must share one portion",
             "give every clip's scene the same noodles.count and noodles.masses_per_noodle", diag);
  }
  if (a.model.fps != b.model.fps) {
    const std::string fps =
        " records " + std::to_string(b.model.fps) + " fps but " + first + " records " + std::to_string(a.model.fps);
    mismatch(ls, i, {"scene.fps"}, fps, "give every clip's scene the same scene.fps", diag);
  }
}

/// The frames clip i's atlas will hold; reports a render range outside the scene's frames.
int atlas_frames(const LoadedSet& ls, std::size_t i, Diagnostics& diag) {
  const SetClipSpec& c = ls.set.clips[i];
  const int total = ls.scenes[i].frame_count();
  if (c.render.first_frame >= total) {
    add_once(diag, clip_at(ls.set, c, "render.first_frame",
                           std::to_string(c.render.first_frame) + " is outside the scene's frames 0.." +
                               std::to_string(total - 1),
                           "pick a frame the clip will have"));
    return 0;
  }
  const int count = c.render.frame_count.value_or(total - c.render.first_frame);
  if (c.render.first_frame + count > total) {
    add_once(diag, clip_at(ls.set, c, "render.frame_count",
                           std::to_string(count) + " frames from frame " + std::to_string(c.render.first_frame) +
                               " run past the scene's " + std::to_string(total) + " frames",
                           "use at most " + std::to_string(total - c.render.first_frame)));
    return 0;
  }
  return count;
}

void check_names(const SetFile& s, Diagnostics& diag) {
  for (std::size_t i = 0; i < s.clips.size(); ++i) {
    const SetClipSpec& c = s.clips[i];
    for (std::size_t j = 0; j < i; ++j) {
      if (s.clips[j].name != c.name || s.clips[j].sweep_point >= 0) continue;  // the sweep checks its own
      diag.add(clip_at(s, c, "name", "clip name '" + c.name + "' is also " + s.clips[j].where + "'s",
                       c.sweep_point < 0 ? "give each clip its own name"
                                         : "rename " + s.clips[j].where + " or give the sweep a 'name:' prefix"));
    }
  }
}

std::optional<Scene> load_clip_scene(const SetFile& s, const SetClipSpec& c, Diagnostics& diag) {
  std::error_code ec;
  if (!fs::is_regular_file(c.scene_path, ec)) {
    diag.add(clip_at(s, c, "scene",
                     "scene file '" + c.scene + "' does not exist (looked for " + c.scene_path.string() + ")",
                     "give the scene's path relative to the set file"));
    return std::nullopt;
  }
  Diagnostics scene_diag;
  std::optional<Scene> sc = load_scene(c.scene_path.string(), scene_diag);
  for (const Diagnostic& d : scene_diag.items()) diag.add(d);
  if (!sc) {
    diag.add(clip_at(s, c, "scene",
                     "scene '" + c.scene + "' does not load (" + std::to_string(scene_diag.size()) + " problems above)",
                     "fix the scene; 'bake validate " + c.scene_path.string() + "' lists its problems"));
  }
  return sc;
}

/// The sweep's base scene, loaded once for all its clips.
struct SweepBase {
  bool tried = false;
  std::optional<yaml::Document> doc;
};

std::optional<Scene> load_sweep_clip(const SetFile& s, SetClipSpec& c, SweepBase& base, Diagnostics& diag) {
  if (!base.tried) {
    base.tried = true;
    const std::optional<Scene> sc = load_clip_scene(s, c, diag);
    if (sc) base.doc = yaml::load_string(sc->text, sc->file, diag);
  }
  if (!base.doc) return std::nullopt;
  std::optional<Scene> sc = load_sweep_scene(base.doc->root, c.scene, s.sweep->points[c.sweep_point],
                                             c.name + "/scene.yaml", s.file, s.sweep->pos, diag);
  if (sc) c.generated_scene = sc->text;
  return sc;
}

bool load_scenes(LoadedSet& ls, Diagnostics& diag) {
  const std::size_t before = diag.size();
  check_names(ls.set, diag);
  SweepBase base;
  for (SetClipSpec& c : ls.set.clips) {
    std::optional<Scene> sc =
        c.sweep_point < 0 ? load_clip_scene(ls.set, c, diag) : load_sweep_clip(ls.set, c, base, diag);
    if (sc) ls.scenes.push_back(std::move(*sc));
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
