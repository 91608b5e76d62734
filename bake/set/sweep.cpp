// A set file's sweep, step 1: the combinations of its grid and cases and their clip names
// (expand_sweep); sweep_scene.cpp makes each one's scene. docs/set-format.md ("Sweeps") is the
// user-facing reference; keep the two in step.
#include "bake/set/sweep.hpp"
#include "bake/set/sweep_key.hpp"

#include <cctype>
#include <charconv>
#include <cstdint>
#include <limits>
#include <map>

#include "atlas/bounded_file.hpp"
#include "atlas/set_manifest.hpp"

namespace np::bake {
namespace {

constexpr const char* kDocs = "see docs/set-format.md, 'Sweeps'";

/// One scene key's values in the grid.
struct Axis {
  std::string key;
  std::vector<SweepOverride> values;
};

SourcePos pos_of(const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  return m.line >= 0 ? SourcePos{m.line + 1, m.column + 1} : SourcePos{};
}

Diagnostic at(const std::string& file, SourcePos p, const std::string& key, std::string message, std::string fix) {
  return Diagnostic{file, p.line, p.column, key, std::move(message), std::move(fix)};
}

YAML::Node child(const YAML::Node& map, const std::string& key) {
  if (!map.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  for (auto it = map.begin(); it != map.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key) return it->second;
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

// One line, whatever style the value was written in, so names and comments do not depend on it.
std::string flow_text(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  std::string out;
  if (n.IsSequence()) {
    for (const YAML::Node& item : n) out += (out.empty() ? "" : ", ") + flow_text(item);
    return "[" + out + "]";
  }
  if (n.IsMap()) {
    for (auto it = n.begin(); it != n.end(); ++it)
      out += (out.empty() ? "" : ", ") + flow_text(it->first) + ": " + flow_text(it->second);
    return "{" + out + "}";
  }
  return "null";
}

bool is_word(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_'; }

bool overlaps(const std::string& a, const std::string& b) {
  return a == b || sweep_key_under(a, b) || sweep_key_under(b, a);
}

// "A..B" with integers A <= B; a quoted one too, since a key's values are never such strings.
std::optional<std::pair<std::int64_t, std::int64_t>> range_of(const YAML::Node& item) {
  if (!item.IsScalar()) return std::nullopt;
  const std::string& s = item.Scalar();
  const std::size_t dots = s.find("..");
  if (dots == std::string::npos || dots == 0) return std::nullopt;
  std::int64_t a = 0;
  std::int64_t b = 0;
  const char* end = s.data() + s.size();
  const auto ra = std::from_chars(s.data(), s.data() + dots, a);
  const auto rb = std::from_chars(s.data() + dots + 2, end, b);
  if (ra.ptr != s.data() + dots || ra.ec != std::errc() || rb.ptr != end || rb.ec != std::errc()) return std::nullopt;
  return std::pair{a, b};
}

SweepOverride make_override(const std::string& key, const YAML::Node& value, const std::string& set_key) {
  return SweepOverride{key, YAML::Clone(value), flow_text(value), set_key, pos_of(value)};
}

bool check_key(const YAML::Node& key_node, const std::string& where, const std::string& file, Diagnostics& diag) {
  if (key_node.IsScalar() && sweep_key_steps(key_node.Scalar())) return true;
  const std::string key = key_node.IsScalar() ? key_node.Scalar() : flow_text(key_node);
  diag.add(at(file, pos_of(key_node), where, "'" + echo(key) + "' is not a scene key",
              "write a dotted key such as noodles.bend_stiffness or tools[0].path.period_s"));
  return false;
}

// Reports a key that another of the same clip's keys also sets (or sets a part of).
bool check_overlap(const std::string& key, const YAML::Node& key_node, const std::vector<std::string>& others,
                   const std::string& set_key, const std::string& file, Diagnostics& diag) {
  for (const std::string& o : others) {
    if (!overlaps(key, o)) continue;
    diag.add(at(file, pos_of(key_node), set_key, "'" + key + "' is also set by '" + o + "' in the same clip",
                "set each scene key once per clip (a key of a case is combined with every grid key)"));
    return false;
  }
  return true;
}

void expand_item(const YAML::Node& item, const std::string& key, const std::string& set_key, int max_points, Axis& axis,
                 const std::string& file, Diagnostics& diag) {
  const auto range = range_of(item);
  if (!range) {
    axis.values.push_back(make_override(key, item, set_key));
    return;
  }
  const auto [a, b] = *range;
  if (a > b) {
    diag.add(at(file, pos_of(item), set_key, "range " + item.Scalar() + " is empty",
                "write A..B with A <= B, such as 1..16"));
    return;
  }
  if (static_cast<std::uint64_t>(b) - static_cast<std::uint64_t>(a) >= static_cast<std::uint64_t>(max_points)) {
    diag.add(at(
        file, pos_of(item), set_key,
        "range " + item.Scalar() + " makes more than the " + std::to_string(max_points) + " clips the set has room for",
        "sweep fewer values: a set holds at most " + std::to_string(atlas::kMaxSetClips) + " clips, clips[] included"));
    return;
  }
  for (std::int64_t v = a; v <= b; ++v) {
    SweepOverride o = make_override(key, YAML::Node(std::to_string(v)), set_key);
    o.pos = pos_of(item);
    axis.values.push_back(std::move(o));
  }
}

std::vector<Axis> read_grid(const YAML::Node& grid, int max_points, const std::string& file, Diagnostics& diag) {
  std::vector<Axis> axes;
  if (!grid.IsDefined()) return axes;
  if (!grid.IsMap() || grid.size() == 0) {
    diag.add(at(file, pos_of(grid), "sweep.grid", "expected a mapping of scene keys to lists of values",
                "write it as 'grid: {scene.seed: [1..16], noodles.bend_stiffness: [0.02, 0.05]}'"));
    return axes;
  }
  std::vector<std::string> keys;
  for (auto it = grid.begin(); it != grid.end(); ++it) {
    if (!check_key(it->first, "sweep.grid", file, diag)) continue;
    Axis axis{it->first.Scalar(), {}};
    const std::string set_key = "sweep.grid." + axis.key;
    if (!check_overlap(axis.key, it->first, keys, set_key, file, diag)) continue;
    keys.push_back(axis.key);
    // A copy: the iterator's `->` yields a temporary, which a range-for would outlive.
    const YAML::Node values = it->second;
    if (!values.IsSequence() || values.size() == 0) {
      diag.add(at(file, pos_of(values), set_key, "expected a non-empty list of values",
                  "write it as [a, b, ...]; [A..B] lists the integers A to B"));
      continue;
    }
    for (const YAML::Node& item : values) expand_item(item, axis.key, set_key, max_points, axis, file, diag);
    axes.push_back(std::move(axis));
  }
  return axes;
}

std::vector<std::vector<SweepOverride>> read_cases(const YAML::Node& cases, const std::vector<Axis>& axes,
                                                   const std::string& file, Diagnostics& diag) {
  std::vector<std::vector<SweepOverride>> out;
  if (!cases.IsDefined()) return out;
  if (!cases.IsSequence() || cases.size() == 0) {
    diag.add(at(file, pos_of(cases), "sweep.cases", "expected a non-empty list of mappings",
                "write each case as '- {scene.seed: 3, noodles.bend_stiffness: 0.05}'"));
    return out;
  }
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const YAML::Node c = cases[i];
    const std::string where = "sweep.cases[" + std::to_string(i) + "]";
    if (!c.IsMap() || c.size() == 0) {
      diag.add(at(file, pos_of(c), where, "a case is a non-empty mapping of scene keys to values",
                  "write it as '- {scene.seed: 3}'"));
      continue;
    }
    std::vector<std::string> keys;
    for (const Axis& a : axes) keys.push_back(a.key);
    std::vector<SweepOverride> overrides;
    for (auto it = c.begin(); it != c.end(); ++it) {
      if (!check_key(it->first, where, file, diag)) continue;
      const std::string key = it->first.Scalar();
      if (!check_overlap(key, it->first, keys, where + "." + key, file, diag)) continue;
      keys.push_back(key);
      overrides.push_back(make_override(key, it->second, where + "." + key));
    }
    out.push_back(std::move(overrides));
  }
  return out;
}

bool within_cap(const std::vector<Axis>& axes, std::size_t cases, int max_points, SourcePos pos,
                const std::string& file, Diagnostics& diag) {
  std::uint64_t total = std::max<std::size_t>(cases, 1);
  std::string factors = cases > 0 ? std::to_string(cases) + " cases" : "";
  for (const Axis& a : axes) {
    total = std::min<std::uint64_t>(total * a.values.size(), std::numeric_limits<std::uint32_t>::max());
    factors += (factors.empty() ? "" : " x ") + std::to_string(a.values.size()) + " " + a.key;
  }
  if (total <= static_cast<std::uint64_t>(max_points)) return true;
  diag.add(at(
      file, pos, "sweep",
      "the sweep makes " + std::to_string(total) + " clips (" + factors + "), more than the " +
          std::to_string(max_points) + " the set has room for",
      "sweep fewer values: a set holds at most " + std::to_string(atlas::kMaxSetClips) + " clips, clips[] included"));
  return false;
}

// Odometer over the grid, last key fastest; false once every key has wrapped round.
bool advance(std::vector<std::size_t>& index, const std::vector<Axis>& axes) {
  for (std::size_t k = axes.size(); k-- > 0;) {
    if (++index[k] < axes[k].values.size()) return true;
    index[k] = 0;
  }
  return false;
}

std::vector<SweepPoint> combinations(const std::vector<Axis>& axes,
                                     const std::vector<std::vector<SweepOverride>>& cases) {
  std::vector<SweepPoint> points;
  const std::vector<std::vector<SweepOverride>> outer =
      cases.empty() ? std::vector<std::vector<SweepOverride>>(1) : cases;
  for (const std::vector<SweepOverride>& c : outer) {
    std::vector<std::size_t> index(axes.size(), 0);
    do {
      SweepPoint p{"", c};
      for (std::size_t k = 0; k < axes.size(); ++k) p.overrides.push_back(axes[k].values[index[k]]);
      points.push_back(std::move(p));
    } while (advance(index, axes));
  }
  return points;
}

// A key as a name part: its a-z 0-9 _ runs joined by '-' ("tools[0].path" -> "tools-0-path").
std::string key_part(const std::string& key) {
  std::string out;
  bool gap = false;
  for (const char c : key) {
    if (!is_word(c)) {
      gap = !out.empty();
      continue;
    }
    if (gap) out += '-';
    gap = false;
    out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

// Each key's name part: its last component, or the whole key where two keys share a last one.
std::map<std::string, std::string> key_labels(const std::vector<SweepPoint>& points) {
  std::map<std::string, std::string> last;
  std::map<std::string, int> uses;
  for (const SweepPoint& p : points) {
    for (const SweepOverride& o : p.overrides) {
      if (last.count(o.key)) continue;
      const std::size_t dot = o.key.rfind('.');
      last[o.key] = key_part(dot == std::string::npos ? o.key : o.key.substr(dot + 1));
      ++uses[last[o.key]];
    }
  }
  for (auto& [key, label] : last) {
    if (uses[label] > 1) label = key_part(key);
  }
  return last;
}

std::string overrides_text(const SweepPoint& p) {
  std::string out;
  for (const SweepOverride& o : p.overrides) out += (out.empty() ? "" : ", ") + o.key + "=" + o.text;
  return out;
}

void name_points(SweepSpec& s, const std::string& prefix, const std::string& file, Diagnostics& diag) {
  const std::map<std::string, std::string> labels = key_labels(s.points);
  std::map<std::string, std::size_t> first;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    SweepPoint& p = s.points[i];
    std::string parts;
    for (const SweepOverride& o : p.overrides)
      parts += (parts.empty() ? "" : "_") + labels.at(o.key) + "-" + sweep_name_part(o.text);
    p.name = prefix.empty() ? parts : prefix + "-" + parts;
    if (!atlas::is_valid_set_name(p.name)) {
      diag.add(at(file, s.pos, "sweep",
                  "the clip of " + overrides_text(p) + " would be named '" + echo(p.name) + "' (" +
                      std::to_string(p.name.size()) + " characters), not a clip name of 1 to 64",
                  "use a shorter 'name:' prefix or fewer keys per clip"));
      return;  // one line is enough: the fix is the same for every clip
    }
    const auto [it, fresh] = first.emplace(p.name, i);
    if (fresh) continue;
    diag.add(at(file, s.pos, "sweep",
                "the clips of " + overrides_text(s.points[it->second]) + " and of " + overrides_text(p) +
                    " would both be named '" + p.name + "'",
                "make the values differ after the name rule (" + std::string(kDocs) + ") or split the sweep"));
  }
}

}  // namespace

std::optional<std::vector<SweepKeyStep>> sweep_key_steps(const std::string& key) {
  std::vector<SweepKeyStep> steps;
  std::size_t i = 0;
  while (i < key.size()) {
    const std::size_t start = i;
    while (i < key.size() && is_word(key[i])) ++i;
    if (i == start) return std::nullopt;
    steps.push_back({key.substr(start, i - start)});
    while (i < key.size() && key[i] == '[') {
      const std::size_t close = key.find(']', i);
      int index = -1;
      const char* first = key.data() + i + 1;
      const char* last = key.data() + (close == std::string::npos ? i + 1 : close);
      const auto r = std::from_chars(first, last, index);
      if (close == std::string::npos || first == last || r.ptr != last || index < 0) return std::nullopt;
      steps.push_back({"", index});
      i = close + 1;
    }
    if (i == key.size()) break;
    if (key[i] != '.' || i + 1 == key.size()) return std::nullopt;
    ++i;
  }
  if (steps.empty()) return std::nullopt;
  return steps;
}

bool sweep_key_under(const std::string& inner, const std::string& outer) {
  return inner.size() > outer.size() && inner.compare(0, outer.size(), outer) == 0 &&
         (inner[outer.size()] == '.' || inner[outer.size()] == '[');
}

std::string sweep_overrides_text(const SweepPoint& point) { return overrides_text(point); }

std::string sweep_name_part(const std::string& text) {
  std::string out;
  bool gap = false;
  for (const char c : text) {
    char k = 0;
    if (is_word(c)) k = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (c == '.') k = 'p';
    if (c == '-') k = 'm';
    if (k == 0) {
      gap = !out.empty();
      continue;
    }
    if (gap) out += '-';
    gap = false;
    out += k;
  }
  return out;
}

SweepSpec expand_sweep(const YAML::Node& sweep, SourcePos pos, const std::string& file, const std::string& prefix,
                       int max_points, Diagnostics& diag) {
  SweepSpec s;
  s.pos = pos;
  const std::size_t before = diag.size();
  const YAML::Node grid = child(sweep, "grid");
  const YAML::Node cases = child(sweep, "cases");
  if (!grid.IsDefined() && !cases.IsDefined()) {
    diag.add(at(file, pos, "sweep", "a sweep needs 'grid:' or 'cases:'",
                "add 'grid: {scene.seed: [1..16]}' or a list of 'cases:'; " + std::string(kDocs)));
    return s;
  }
  const std::vector<Axis> axes = read_grid(grid, max_points, file, diag);
  const std::vector<std::vector<SweepOverride>> cs = read_cases(cases, axes, file, diag);
  if (diag.size() != before || !within_cap(axes, cs.size(), max_points, pos, file, diag)) return s;
  s.points = combinations(axes, cs);
  name_points(s, prefix, file, diag);
  if (diag.size() != before) s.points.clear();
  return s;
}

}  // namespace np::bake
