#include "atlas/set_manifest.hpp"

#include <array>
#include <cmath>
#include <system_error>
#include <tuple>
#include <unordered_set>

#include "atlas/bounded_file.hpp"
#include "atlas/json_reader.hpp"
#include "atlas/manifest.hpp"
#include "atlas/manifest_io.hpp"
#include "atlas/staged_path.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace np::atlas {
namespace {

constexpr const char* kRebakeFix = "rebake the set with 'bake set'";

// One table per enum keeps the names and the values from drifting apart.
constexpr std::array<std::pair<MotionKind, std::string_view>, 4> kKinds = {{{MotionKind::kRest, "rest"},
                                                                            {MotionKind::kSwing, "swing"},
                                                                            {MotionKind::kCircle, "circle"},
                                                                            {MotionKind::kJerk, "jerk"}}};
constexpr std::array<std::pair<MotionAxis, std::string_view>, 3> kAxes = {
    {{MotionAxis::kNone, "none"}, {MotionAxis::kX, "x"}, {MotionAxis::kY, "y"}}};
constexpr std::array<std::pair<MotionSense, std::string_view>, 3> kSenses = {
    {{MotionSense::kNone, "none"}, {MotionSense::kCcw, "ccw"}, {MotionSense::kCw, "cw"}}};

template <typename E, std::size_t N>
std::string_view name_of(const std::array<std::pair<E, std::string_view>, N>& table, E e) {
  for (const auto& [v, n] : table) {
    if (v == e) return n;
  }
  return "?";
}

template <typename E, std::size_t N>
std::optional<E> value_of(const std::array<std::pair<E, std::string_view>, N>& table, std::string_view s) {
  for (const auto& [v, n] : table) {
    if (n == s) return v;
  }
  return std::nullopt;
}

template <typename E, std::size_t N>
std::string choices(const std::array<std::pair<E, std::string_view>, N>& table) {
  std::string out;
  for (const auto& [v, n] : table) out += (out.empty() ? "" : ", ") + std::string(n);
  return out;
}

/// Reads an enum member by name; reports unknown names with the list of known ones.
template <typename E, std::size_t N>
E read_enum(JsonReader& r, const std::string& key, const std::array<std::pair<E, std::string_view>, N>& table) {
  const json* v = r.get(key);
  if (v == nullptr) return table[0].first;
  const std::string s = v->is_string() ? v->get<std::string>() : v->dump();
  const std::optional<E> e = value_of(table, s);
  if (!e) r.report(key, "'" + echo(s) + "' is not one of " + choices(table), "use one of " + choices(table));
  return e.value_or(table[0].first);
}

MotionDescriptor read_motion(const json& j, const std::string& path, const std::string& file, Diagnostics& diag) {
  JsonReader r(j, path, file, diag, kRebakeFix);
  MotionDescriptor d;
  if (!j.is_object()) return d;
  d.kind = read_enum(r, "kind", kKinds);
  d.axis = read_enum(r, "axis", kAxes);
  d.sense = read_enum(r, "sense", kSenses);
  d.frequency_hz = r.number("frequency_hz");
  d.amplitude_m = r.number("amplitude_m");
  return d;
}

SetClip read_clip(const json& j, const std::string& path, const std::string& file, Diagnostics& diag) {
  JsonReader r(j, path, file, diag, kRebakeFix);
  SetClip c;
  if (!j.is_object()) return c;
  c.name = r.string("name");
  c.atlas = r.string("atlas");
  c.clip = r.string("clip");
  c.frame_count = static_cast<int>(r.integer("frame_count", 1, kMaxFrames));
  c.fps = r.number("fps");
  if (const json* m = r.get("motion")) c.motion = read_motion(*m, r.key("motion"), file, diag);
  return c;
}

void read_transitions(const json* arr, const std::string& file, SetManifest& m, Diagnostics& diag) {
  if (arr == nullptr) return;
  if (!arr->is_array()) {
    diag.add(Diagnostic{file, 0, 0, "transitions",
                        "expected an array of [from_clip, from_frame, to_clip, to_frame, cost]", kRebakeFix});
    return;
  }
  if (arr->size() > static_cast<std::size_t>(kMaxSetTransitions)) {
    diag.add(Diagnostic{
        file, 0, 0, "transitions",
        std::to_string(arr->size()) + " transitions exceed the limit of " + std::to_string(kMaxSetTransitions),
        kRebakeFix});
    return;
  }
  m.transitions.reserve(arr->size());
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const json& e = (*arr)[i];
    const bool shape = e.is_array() && e.size() == 5 && e[4].is_number();
    bool ints = shape;
    for (std::size_t k = 0; ints && k < 4; ++k) {
      ints = e[k].is_number_integer() && e[k].get<long long>() >= 0 && e[k].get<long long>() <= kMaxFrames;
    }
    if (!ints) {
      diag.add(Diagnostic{file, 0, 0, "transitions[" + std::to_string(i) + "]",
                          "expected [from_clip, from_frame, to_clip, to_frame, cost] with non-negative integer indices",
                          kRebakeFix});
      return;
    }
    m.transitions.push_back({e[0].get<int>(), e[1].get<int>(), e[2].get<int>(), e[3].get<int>(), e[4].get<double>()});
  }
}

bool finite_at_least(double x, double lo) { return std::isfinite(x) && x >= lo; }

// The descriptor's fields that do not apply to its kind must be neutral, so that a player can
// match on every field without first asking which ones count.
void check_motion(const MotionDescriptor& d, const std::string& key, const std::string& file, Diagnostics& diag) {
  auto bad = [&](const std::string& k, const std::string& msg) {
    diag.add(Diagnostic{file, 0, 0, key + "." + k, msg, kRebakeFix});
  };
  const bool axial = d.kind == MotionKind::kSwing || d.kind == MotionKind::kJerk;
  const bool periodic = d.kind == MotionKind::kSwing || d.kind == MotionKind::kCircle;
  const std::string kind(to_string(d.kind));
  if (axial != (d.axis != MotionAxis::kNone))
    bad("axis", axial ? "a " + kind + " needs axis x or y" : "must be 'none' for a " + kind);
  if ((d.kind == MotionKind::kCircle) != (d.sense != MotionSense::kNone)) {
    bad("sense", d.kind == MotionKind::kCircle ? "a circle needs sense ccw or cw" : "must be 'none' for a " + kind);
  }
  if (!finite_at_least(d.frequency_hz, 0.0) || periodic != (d.frequency_hz > 0.0)) {
    bad("frequency_hz", periodic ? "a " + kind + " needs a finite frequency > 0 Hz" : "must be 0 for a " + kind);
  }
  const bool moves = d.kind != MotionKind::kRest;
  if (!finite_at_least(d.amplitude_m, 0.0) || moves != (d.amplitude_m > 0.0)) {
    bad("amplitude_m", moves ? "a " + kind + " needs a finite amplitude > 0 m" : "must be 0 for a rest");
  }
}

void check_clip(const SetClip& c, const std::string& key, const std::string& file, Diagnostics& diag) {
  auto bad = [&](const std::string& k, const std::string& msg, const std::string& fix = kRebakeFix) {
    diag.add(Diagnostic{file, 0, 0, key + "." + k, msg, fix});
  };
  if (!is_valid_set_name(c.name))
    bad("name", "'" + echo(c.name) + "' is not a clip name", "use 1 to 64 characters of a-z, 0-9, '_' and '-'");
  if (!is_safe_relative_path(c.atlas))
    bad("atlas", "'" + echo(c.atlas) + "' is not a relative path inside the set directory");
  if (!c.clip.empty() && !is_safe_relative_path(c.clip)) {
    bad("clip", "'" + echo(c.clip) + "' is not a relative path inside the set directory");
  }
  if (c.frame_count < 1 || c.frame_count > kMaxFrames) {
    bad("frame_count", std::to_string(c.frame_count) + " is outside 1.." + std::to_string(kMaxFrames));
  }
  if (!std::isfinite(c.fps) || c.fps <= 0.0) bad("fps", "must be a positive number of frames per second");
  check_motion(c.motion, key + ".motion", file, diag);
}

auto sort_key(const SetTransition& t) { return std::tie(t.from_clip, t.from_frame, t.cost, t.to_clip, t.to_frame); }

void check_transitions(const SetManifest& m, const std::string& file, Diagnostics& diag) {
  const int n = static_cast<int>(m.clips.size());
  for (std::size_t i = 0; i < m.transitions.size(); ++i) {
    const SetTransition& t = m.transitions[i];
    const std::string key = "transitions[" + std::to_string(i) + "]";
    auto bad = [&](const std::string& msg) { diag.add(Diagnostic{file, 0, 0, key, msg, kRebakeFix}); };
    if (t.from_clip < 0 || t.from_clip >= n || t.to_clip < 0 || t.to_clip >= n) {
      bad("clip index outside 0.." + std::to_string(n - 1));
    } else if (t.from_clip == t.to_clip) {
      bad("from_clip and to_clip are both " + std::to_string(t.from_clip) + " (in-clip jumps belong in the atlas)");
    } else if (t.from_frame < 0 || t.from_frame >= m.clips[t.from_clip].frame_count) {
      bad("from_frame " + std::to_string(t.from_frame) + " is outside clip '" + m.clips[t.from_clip].name + "' (0.." +
          std::to_string(m.clips[t.from_clip].frame_count - 1) + ")");
    } else if (t.to_frame < 0 || t.to_frame >= m.clips[t.to_clip].frame_count) {
      bad("to_frame " + std::to_string(t.to_frame) + " is outside clip '" + m.clips[t.to_clip].name + "' (0.." +
          std::to_string(m.clips[t.to_clip].frame_count - 1) + ")");
    } else if (!finite_at_least(t.cost, 0.0)) {
      bad("the cost must be finite and >= 0");
    } else if (i > 0 && sort_key(t) < sort_key(m.transitions[i - 1])) {
      bad("out of order: transitions are sorted by (from_clip, from_frame, cost, to_clip, to_frame)");
    } else {
      continue;
    }
    return;  // one bad entry is enough to say the list needs rebaking
  }
}


}  // namespace

std::string_view to_string(MotionKind k) { return name_of(kKinds, k); }
std::string_view to_string(MotionAxis a) { return name_of(kAxes, a); }
std::string_view to_string(MotionSense s) { return name_of(kSenses, s); }
std::optional<MotionKind> motion_kind_from_string(std::string_view s) { return value_of(kKinds, s); }
std::optional<MotionAxis> motion_axis_from_string(std::string_view s) { return value_of(kAxes, s); }
std::optional<MotionSense> motion_sense_from_string(std::string_view s) { return value_of(kSenses, s); }

bool is_valid_set_name(std::string_view name) {
  if (name.empty() || name.size() > 64) return false;
  for (const char c : name) {
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-')) return false;
  }
  return true;
}

bool is_safe_relative_path(std::string_view path) {
  if (path.empty() || path.front() == '/') return false;
  std::size_t start = 0;
  while (start <= path.size()) {
    const std::size_t end = std::min(path.find('/', start), path.size());
    const std::string_view part = path.substr(start, end - start);
    if (part.empty() || part == "." || part == "..") return false;
    for (const char c : part) {
      if (c == '\\' || static_cast<unsigned char>(c) < 0x20) return false;
    }
    start = end + 1;
  }
  return true;
}

fs::path set_dir_of(const fs::path& path) {
  std::error_code ec;
  if (path.filename() == kSetManifestFile && fs::is_regular_file(path, ec)) return path.parent_path();
  return path;
}

json to_json(const SetManifest& m) {
  json clips = json::array();
  for (const SetClip& c : m.clips) {
    const MotionDescriptor& d = c.motion;
    clips.push_back(json{{"name", c.name},
                         {"atlas", c.atlas},
                         {"clip", c.clip},
                         {"frame_count", c.frame_count},
                         {"fps", c.fps},
                         {"motion", json{{"kind", to_string(d.kind)},
                                         {"axis", to_string(d.axis)},
                                         {"sense", to_string(d.sense)},
                                         {"frequency_hz", d.frequency_hz},
                                         {"amplitude_m", d.amplitude_m}}}});
  }
  json transitions = json::array();
  for (const SetTransition& t : m.transitions) {
    transitions.push_back(json::array({t.from_clip, t.from_frame, t.to_clip, t.to_frame, t.cost}));
  }
  json j = json::object();
  j["format"] = m.format;
  j["version"] = m.version;
  j["name"] = m.name;
  j["clips"] = std::move(clips);
  j["transitions"] = std::move(transitions);
  return j;
}

SetManifest set_from_json(const json& j, const std::string& file, Diagnostics& diag) {
  SetManifest m;
  const std::size_t before = diag.size();
  JsonReader root(j, "", file, diag, kRebakeFix);
  if (!j.is_object()) return m;
  m.format = root.string("format");
  if (m.format != kSetFormat) {
    root.report("format", "'" + echo(m.format) + "' is not a noodlepan set (expected '" + kSetFormat + "')",
                "point at a directory written by 'bake set'");
    return m;
  }
  m.version = static_cast<int>(root.integer("version", 0, 1'000'000));
  if (m.version != kSetFormatVersion) {
    root.report("version",
                "set format version " + std::to_string(m.version) + " is not supported (this reader knows " +
                    std::to_string(kSetFormatVersion) + ")",
                kRebakeFix);
    return m;
  }
  m.name = root.string("name");
  if (const json* clips = root.get("clips")) {
    if (!clips->is_array() || clips->empty() || clips->size() > static_cast<std::size_t>(kMaxSetClips)) {
      root.report("clips", "expected an array of 1 to " + std::to_string(kMaxSetClips) + " clips", kRebakeFix);
    } else {
      for (std::size_t i = 0; i < clips->size(); ++i) {
        m.clips.push_back(read_clip((*clips)[i], "clips[" + std::to_string(i) + "]", file, diag));
      }
    }
  }
  read_transitions(root.get("transitions"), file, m, diag);
  if (diag.size() == before) validate_set_manifest(m, file, diag);
  return m;
}

void validate_set_manifest(const SetManifest& m, const std::string& file, Diagnostics& diag) {
  auto bad = [&](const std::string& key, const std::string& msg) {
    diag.add(Diagnostic{file, 0, 0, key, msg, kRebakeFix});
  };
  if (m.format != kSetFormat) bad("format", "expected '" + std::string(kSetFormat) + "'");
  if (m.version != kSetFormatVersion) bad("version", "expected " + std::to_string(kSetFormatVersion));
  if (!is_valid_set_name(m.name))
    bad("name", "'" + echo(m.name) + "' is not a set name (1 to 64 characters of a-z, 0-9, '_', '-')");
  if (m.clips.empty() || m.clips.size() > static_cast<std::size_t>(kMaxSetClips)) {
    bad("clips", std::to_string(m.clips.size()) + " clips is outside 1.." + std::to_string(kMaxSetClips));
    return;
  }
  std::unordered_set<std::string> names;
  for (std::size_t i = 0; i < m.clips.size(); ++i) {
    const std::string key = "clips[" + std::to_string(i) + "]";
    check_clip(m.clips[i], key, file, diag);
    if (!names.insert(m.clips[i].name).second) bad(key + ".name", "'" + echo(m.clips[i].name) + "' names two clips");
  }
  if (m.transitions.size() > static_cast<std::size_t>(kMaxSetTransitions)) {
    bad("transitions", std::to_string(m.transitions.size()) + " transitions exceed the limit of " +
                           std::to_string(kMaxSetTransitions));
    return;
  }
  check_transitions(m, file, diag);
}

std::optional<SetManifest> read_set_manifest(const fs::path& path, Diagnostics& diag) {
  const fs::path dir = set_dir_of(path);
  const fs::path file_path = dir / kSetManifestFile;
  const std::string file = file_path.string();
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    diag.add(Diagnostic{dir.string(), 0, 0, "", "is not a set directory (it does not exist or is not a directory)",
                        "pass the directory 'bake set -o' wrote"});
    return std::nullopt;
  }
  const std::optional<std::string> text =
      read_bounded(file_path, kMaxSetManifestBytes, "the set manifest", "pass a directory written by 'bake set', which ends with set.json", diag);
  if (!text) return std::nullopt;
  const std::optional<json> j = parse_json(*text, file, kRebakeFix, diag);
  if (!j) return std::nullopt;
  const std::size_t before = diag.size();
  SetManifest m = set_from_json(*j, file, diag);
  for (std::size_t i = 0; diag.size() == before && i < m.clips.size(); ++i) {
    if (!fs::is_regular_file(dir / m.clips[i].atlas / kManifestFile, ec)) {
      diag.add(Diagnostic{file, 0, 0, "clips[" + std::to_string(i) + "].atlas",
                          "atlas '" + (dir / m.clips[i].atlas).string() + "' has no atlas.json", kRebakeFix});
    }
  }
  if (diag.size() != before) return std::nullopt;
  return m;
}

SetManifest load_set_manifest(const fs::path& dir) {
  Diagnostics diag;
  std::optional<SetManifest> m = read_set_manifest(dir, diag);
  if (!m) throw first_problem(diag, ExitCode::kBadInput);
  return *std::move(m);
}

void write_set_manifest(const SetManifest& m, const fs::path& dir) {
  const fs::path file_path = dir / kSetManifestFile;
  Diagnostics diag;
  validate_set_manifest(m, file_path.string(), diag);
  if (!diag.empty()) {
    throw UserError(ExitCode::kRuntime,
                    "internal error: refusing to write an invalid set manifest: " + format(diag.items().front()));
  }
  write_text_file(file_path, to_json(m).dump(1) + "\n", "the set manifest");
}

}  // namespace np::atlas
