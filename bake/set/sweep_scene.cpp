// A sweep clip's scene: the base scene's YAML with the clip's overrides set, emitted as the
// clip's scene text and loaded like any scene, its problems moved to the set file's overrides.
#include <optional>
#include <string>
#include <vector>

#include "bake/set/sweep.hpp"
#include "bake/set/sweep_key.hpp"

namespace np::bake {
namespace {

Diagnostic at(const std::string& file, SourcePos p, const std::string& key, std::string message, std::string fix) {
  return Diagnostic{file, p.line, p.column, key, std::move(message), std::move(fix)};
}

bool descend(YAML::Node& cur, const SweepKeyStep& step, const std::string& done, const SweepOverride& o,
             const std::string& file, Diagnostics& diag) {
  const YAML::Node& view = cur;
  if (step.index >= 0) {
    if (view.IsSequence() && static_cast<std::size_t>(step.index) < view.size()) {
      cur.reset(cur[static_cast<std::size_t>(step.index)]);
      return true;
    }
    const std::string has = view.IsSequence() ? "a list of " + std::to_string(view.size()) + " entries" : "not a list";
    diag.add(at(file, o.pos, o.set_key,
                "'" + done + "' is " + has + " in the base scene, so '" + o.key + "' does not exist",
                "use an index the base scene's list has, or override '" + done + "' whole"));
    return false;
  }
  if (view.IsMap() || view.IsNull()) {
    if (!view[step.name].IsDefined()) cur[step.name] = YAML::Node(YAML::NodeType::Map);
    cur.reset(cur[step.name]);
    return true;
  }
  diag.add(at(file, o.pos, o.set_key,
              "'" + done + "' is " + (view.IsSequence() ? "a list" : "a value") + " in the base scene, so '" + o.key +
                  "' cannot be set",
              "check the key in docs/scene.md, or override '" + done + "' whole"));
  return false;
}

bool set_override(YAML::Node& root, const SweepOverride& o, const std::string& file, Diagnostics& diag) {
  const std::vector<SweepKeyStep> steps = *sweep_key_steps(o.key);
  YAML::Node cur;
  cur.reset(root);
  std::string done;
  for (std::size_t i = 0; i + 1 < steps.size(); ++i) {
    if (!descend(cur, steps[i], done, o, file, diag)) return false;
    done +=
        steps[i].index >= 0 ? "[" + std::to_string(steps[i].index) + "]" : (done.empty() ? "" : ".") + steps[i].name;
  }
  const SweepKeyStep& last = steps.back();
  if (last.index >= 0) {
    const YAML::Node& view = cur;
    if (!view.IsSequence() || static_cast<std::size_t>(last.index) >= view.size())
      return descend(cur, last, done, o, file, diag);  // reports the missing entry
    cur[static_cast<std::size_t>(last.index)] = YAML::Clone(o.value);
    return true;
  }
  const YAML::Node& view = cur;
  if (!view.IsMap() && !view.IsNull()) return descend(cur, last, done, o, file, diag);
  cur[last.name] = YAML::Clone(o.value);
  return true;
}

/// True if `path` is written in `base` (so a problem there is not one a sweep created).
bool base_has(const YAML::Node& base, const std::string& path) {
  const std::optional<std::vector<SweepKeyStep>> steps = sweep_key_steps(path);
  if (!steps) return false;
  YAML::Node cur;
  cur.reset(base);
  for (const SweepKeyStep& s : *steps) {
    const YAML::Node& view = cur;
    if (s.index >= 0 && view.IsSequence() && static_cast<std::size_t>(s.index) < view.size()) {
      cur.reset(view[static_cast<std::size_t>(s.index)]);
    } else if (s.index < 0 && view.IsMap() && view[s.name].IsDefined()) {
      cur.reset(view[s.name]);
    } else {
      return false;
    }
  }
  return true;
}

const SweepOverride* owner(const SweepPoint& p, const std::string& key, const YAML::Node& base) {
  for (const SweepOverride& o : p.overrides) {
    if (key == o.key || sweep_key_under(key, o.key)) return &o;
  }
  for (const SweepOverride& o : p.overrides) {
    if (sweep_key_under(o.key, key) && !base_has(base, key)) return &o;
  }
  return nullptr;
}

Diagnostic moved(const Diagnostic& d, const SweepPoint& p, const YAML::Node& base, const std::string& set_file,
                 SourcePos sweep_pos) {
  const SweepOverride* o = owner(p, d.key, base);
  if (o == nullptr) {
    const std::string key = d.key.empty() ? "" : d.key + ": ";
    return at(set_file, sweep_pos, "sweep",
              "clip '" + p.name + "' (" + sweep_overrides_text(p) + "): " + key + d.message, d.fix);
  }
  if (sweep_key_under(o->key, d.key))
    return at(set_file, o->pos, o->set_key, "scene key '" + d.key + "': " + d.message, d.fix);
  return at(set_file, o->pos, o->set_key + d.key.substr(o->key.size()), d.message, d.fix);
}

}  // namespace

void add_once(Diagnostics& diag, Diagnostic d) {
  for (const Diagnostic& e : diag.items()) {
    if (e.file == d.file && e.line == d.line && e.column == d.column && e.key == d.key && e.message == d.message)
      return;
  }
  diag.add(std::move(d));
}

const SweepOverride* sweep_override_of(const SweepPoint& point, const std::string& scene_key) {
  for (const SweepOverride& o : point.overrides) {
    if (scene_key == o.key || sweep_key_under(scene_key, o.key)) return &o;
  }
  return nullptr;
}

std::optional<std::string> sweep_scene_text(const YAML::Node& base, const std::string& base_label,
                                            const SweepPoint& point, const std::string& set_file, Diagnostics& diag) {
  YAML::Node root = YAML::Clone(base);
  bool ok = true;
  for (const SweepOverride& o : point.overrides) ok = set_override(root, o, set_file, diag) && ok;
  if (!ok) return std::nullopt;
  std::string header = "# sweep of " + base_label + ": " + sweep_overrides_text(point);
  for (char& c : header) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  YAML::Emitter out;
  out << root;
  return header + "\n" + out.c_str() + "\n";
}

std::optional<Scene> load_sweep_scene(const YAML::Node& base, const std::string& base_label, const SweepPoint& point,
                                      const std::string& scene_name, const std::string& set_file, SourcePos sweep_pos,
                                      Diagnostics& diag) {
  Diagnostics text_diag;
  const std::optional<std::string> text = sweep_scene_text(base, base_label, point, set_file, text_diag);
  for (const Diagnostic& d : text_diag.items()) add_once(diag, d);
  if (!text) return std::nullopt;
  Diagnostics scene_diag;
  std::optional<Scene> scene = load_scene_text(*text, scene_name, scene_diag);
  for (const Diagnostic& d : scene_diag.items()) add_once(diag, moved(d, point, base, set_file, sweep_pos));
  if (!scene_diag.empty()) return std::nullopt;
  return scene;
}

}  // namespace np::bake
