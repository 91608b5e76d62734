#include "atlas/yaml_strict.hpp"

#include "atlas/bounded_file.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include <yaml-cpp/eventhandler.h>

namespace np::yaml {
namespace {

std::string number_text(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

const char* type_name(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Null: return "null";
    case YAML::NodeType::Scalar: return "a scalar";
    case YAML::NodeType::Sequence: return "a list";
    case YAML::NodeType::Map: return "a mapping";
    default: return "undefined";
  }
}

// A problem the bounds pass found, at a place in the text.
struct BoundsError {
  YAML::Mark mark;
  std::string message;
  std::string fix;
};

// Walks the parser's events before any node is built: aliases are refused (a few nested ones
// expand a 300-byte file into gigabytes when the tree is walked), and so is nesting deeper than
// kMaxDepth (the parser and every reader recurse per level), and a second document (`---`), which
// YAML::Load would drop without a word.
class BoundsPass : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ > 1) {
      throw BoundsError{mark, "a second YAML document ('---') follows the first",
                        "one document per file: remove the '---' line and merge or delete what follows"};
    }
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override {
    throw BoundsError{mark, "YAML aliases (*name) are not allowed", "write the value out in full where it is used"};
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    enter(mark);
  }
  void OnSequenceEnd() override { --depth_; }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    enter(mark);
  }
  void OnMapEnd() override { --depth_; }

 private:
  void enter(const YAML::Mark& mark) {
    if (++depth_ > kMaxDepth) {
      throw BoundsError{mark, "nested more than " + std::to_string(kMaxDepth) + " levels deep",
                        "flatten the file: no setting nests that deep"};
    }
  }
  int depth_ = 0;
  int documents_ = 0;
};

void check_bounds(const std::string& text) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  BoundsPass pass;
  while (parser.HandleNextDocument(pass)) {
  }
}

std::optional<Document> parse(std::string text, const std::string& name, Diagnostics& diag) {
  if (text.size() > kMaxBytes) {
    diag.add({name, 0, 0, "", "the file is " + std::to_string(text.size()) + " bytes, more than the " +
                                  std::to_string(kMaxBytes) + " a settings file may be",
              "check the path: no scene, set or config is that long"});
    return std::nullopt;
  }
  try {
    check_bounds(text);
    Document doc{name, std::move(text), {}};
    doc.root = YAML::Load(doc.text);
    if (doc.root.IsNull()) {
      diag.add({name, 0, 0, "", "the file is empty (or holds only comments)",
                "check the path; a settings file holds top-level keys, such as a scene's 'scene:' or a kiosk config's "
                "'display:'"});
      return std::nullopt;
    }
    if (!doc.root.IsMap()) {
      diag.add({name, doc.root.Mark().line + 1, doc.root.Mark().column + 1, "",
                std::string("the top level is ") + type_name(doc.root) + ", not a mapping",
                "start the file with its top-level keys, such as a scene's 'scene:'"});
      return std::nullopt;
    }
    return doc;
  } catch (const BoundsError& e) {
    diag.add({name, e.mark.line + 1, e.mark.column + 1, "", e.message, e.fix});
    return std::nullopt;
  } catch (const YAML::ParserException& e) {
    diag.add({name, e.mark.line + 1, e.mark.column + 1, "", "YAML syntax error: " + e.msg,
              "check indentation and quoting near this place"});
    return std::nullopt;
  }
}

}  // namespace

std::optional<Document> load_file(const std::string& path, Diagnostics& diag) {
  std::optional<std::string> text = read_bounded(path, kMaxBytes, "the file", "check the path and its permissions", diag);
  if (!text) return std::nullopt;
  return parse(*std::move(text), path, diag);
}

std::optional<Document> load_string(const std::string& text, const std::string& name, Diagnostics& diag) {
  return parse(text, name, diag);
}

bool Range::contains(double v) const {
  if (min_exclusive ? !(v > min) : !(v >= min)) return false;
  if (max_exclusive ? !(v < max) : !(v <= max)) return false;
  return true;
}

std::string Range::describe() const {
  const bool has_min = std::isfinite(min);
  const bool has_max = std::isfinite(max);
  if (has_min && has_max) {
    return std::string("in ") + (min_exclusive ? "(" : "[") + number_text(min) + ", " + number_text(max) +
           (max_exclusive ? ")" : "]");
  }
  if (has_min) return std::string(min_exclusive ? "> " : ">= ") + number_text(min);
  if (has_max) return std::string(max_exclusive ? "< " : "<= ") + number_text(max);
  return "finite";
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

MapReader::MapReader(YAML::Node node, std::string file, std::string path, Diagnostics& diag)
    : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)), diag_(diag) {}

std::string MapReader::key_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

Diagnostic MapReader::at(const YAML::Node& where, const std::string& key, std::string message,
                         std::string fix) const {
  const YAML::Mark m = where.IsDefined() ? where.Mark() : node_.Mark();
  // yaml-cpp gives -1 for nodes that did not come from text; report "unknown" as 0.
  const int line = m.line >= 0 ? m.line + 1 : 0;
  const int col = m.column >= 0 ? m.column + 1 : 0;
  return Diagnostic{file_, line, col, key_path(key), std::move(message), std::move(fix)};
}

YAML::Node MapReader::lookup(const std::string& key) {
  known_.insert(key);
  if (!node_.IsDefined() || !node_.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (it->first.IsScalar() && it->first.Scalar() == key) return it->second;
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

bool MapReader::has(const std::string& key) { return lookup(key).IsDefined(); }

void MapReader::error(const std::string& key, const std::string& message, const std::string& fix) {
  diag_.add(at(lookup(key), key, message, fix));
}

double MapReader::number(const std::string& key, double fallback, Range range) {
  const YAML::Node n = lookup(key);
  if (!n.IsDefined()) return fallback;
  double v = 0.0;
  bool ok = n.IsScalar();
  if (ok) {
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      ok = false;
    }
  }
  if (!ok || !std::isfinite(v)) {
    diag_.add(at(n, key, "expected a number, got " + (n.IsScalar() ? "'" + echo(n.Scalar()) + "'" : type_name(n)),
                 "write a plain number such as " + number_text(fallback)));
    return fallback;
  }
  if (!range.contains(v)) {
    diag_.add(at(n, key, "value " + number_text(v) + " is out of range", "use a value " + range.describe()));
    return fallback;
  }
  return v;
}

double MapReader::required_number(const std::string& key, Range range) {
  if (!has(key)) {
    diag_.add(at(YAML::Node(YAML::NodeType::Undefined), key, "required key is missing",
                 "add '" + key + ":' with a value " + range.describe()));
    return std::isfinite(range.min) ? range.min : 0.0;
  }
  return number(key, std::isfinite(range.min) ? range.min : 0.0, range);
}

std::int64_t MapReader::integer(const std::string& key, std::int64_t fallback, std::int64_t min, std::int64_t max) {
  const YAML::Node n = lookup(key);
  if (!n.IsDefined()) return fallback;
  std::int64_t v = 0;
  bool ok = n.IsScalar();
  if (ok) {
    try {
      v = n.as<std::int64_t>();
    } catch (const YAML::Exception&) {
      ok = false;
    }
  }
  if (!ok) {
    diag_.add(at(n, key, "expected an integer, got " + (n.IsScalar() ? "'" + echo(n.Scalar()) + "'" : type_name(n)),
                 "write a whole number such as " + std::to_string(fallback)));
    return fallback;
  }
  if (v < min || v > max) {
    diag_.add(at(n, key, "value " + std::to_string(v) + " is out of range",
                 "use a whole number in [" + std::to_string(min) + ", " + std::to_string(max) + "]"));
    return fallback;
  }
  return v;
}

bool MapReader::boolean(const std::string& key, bool fallback) {
  const YAML::Node n = lookup(key);
  if (!n.IsDefined()) return fallback;
  try {
    if (n.IsScalar()) return n.as<bool>();
  } catch (const YAML::Exception&) {
  }
  diag_.add(at(n, key, "expected true or false", "write 'true' or 'false'"));
  return fallback;
}

std::string MapReader::string(const std::string& key, const std::string& fallback) {
  const YAML::Node n = lookup(key);
  if (!n.IsDefined()) return fallback;
  if (!n.IsScalar()) {
    diag_.add(at(n, key, std::string("expected a string, got ") + type_name(n), "write a plain string"));
    return fallback;
  }
  return n.Scalar();
}

std::string MapReader::choice(const std::string& key, const std::string& fallback,
                              std::initializer_list<std::string_view> allowed) {
  const std::string v = string(key, fallback);
  if (std::find(allowed.begin(), allowed.end(), v) != allowed.end()) return v;
  std::string list;
  for (std::string_view a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
  diag_.add(at(lookup(key), key, "unknown value '" + echo(v) + "'", "use one of: " + list));
  return fallback;
}

std::vector<double> MapReader::numbers(const std::string& key, std::vector<double> fallback, int count, Range range) {
  const YAML::Node n = lookup(key);
  if (!n.IsDefined()) return fallback;
  const std::string want = count >= 0 ? "a list of " + std::to_string(count) + " numbers" : "a list of numbers";
  if (!n.IsSequence() || (count >= 0 && static_cast<int>(n.size()) != count)) {
    diag_.add(at(n, key, "expected " + want, "write it as [a, b, ...]"));
    return fallback;
  }
  std::vector<double> out;
  for (const YAML::Node& item : n) {
    double v = 0.0;
    try {
      v = item.as<double>();
    } catch (const YAML::Exception&) {
      diag_.add(at(item, key, "expected " + want, "every entry must be a number"));
      return fallback;
    }
    if (!std::isfinite(v) || !range.contains(v)) {
      diag_.add(at(item, key, "entry " + number_text(v) + " is out of range", "use values " + range.describe()));
      return fallback;
    }
    out.push_back(v);
  }
  return out;
}

std::vector<std::vector<double>> MapReader::number_rows(const std::string& key, int inner, Range range) {
  const YAML::Node n = lookup(key);
  std::vector<std::vector<double>> rows;
  if (!n.IsDefined()) return rows;
  if (!n.IsSequence()) {
    diag_.add(at(n, key, "expected a list of rows", "write it as [[a, b, ...], ...]"));
    return rows;
  }
  for (const YAML::Node& row : n) {
    if (!row.IsSequence() || static_cast<int>(row.size()) != inner) {
      diag_.add(at(row, key, "expected a row of " + std::to_string(inner) + " numbers", "write each row as [a, b, ...]"));
      return {};
    }
    std::vector<double> r;
    for (const YAML::Node& item : row) {
      double v = 0.0;
      try {
        v = item.as<double>();
      } catch (const YAML::Exception&) {
        diag_.add(at(item, key, "expected a number", "every entry must be a number"));
        return {};
      }
      if (!std::isfinite(v) || !range.contains(v)) {
        diag_.add(at(item, key, "entry " + number_text(v) + " is out of range", "use values " + range.describe()));
        return {};
      }
      r.push_back(v);
    }
    rows.push_back(std::move(r));
  }
  return rows;
}

MapReader MapReader::map(const std::string& key) {
  YAML::Node n = lookup(key);
  if (n.IsDefined() && !n.IsMap() && !n.IsNull()) {
    diag_.add(at(n, key, std::string("expected a mapping, got ") + type_name(n), "indent its keys under '" + key + ":'"));
    n = YAML::Node(YAML::NodeType::Undefined);
  }
  return MapReader(n, file_, key_path(key), diag_);
}

std::vector<MapReader> MapReader::maps(const std::string& key) {
  const YAML::Node n = lookup(key);
  std::vector<MapReader> out;
  if (!n.IsDefined() || n.IsNull()) return out;
  if (!n.IsSequence()) {
    diag_.add(at(n, key, std::string("expected a list, got ") + type_name(n), "write each entry as '- key: value'"));
    return out;
  }
  for (std::size_t i = 0; i < n.size(); ++i) {
    const YAML::Node item = n[i];
    const std::string p = key_path(key) + "[" + std::to_string(i) + "]";
    if (!item.IsMap()) {
      diag_.add(at(item, key, std::string("entry ") + std::to_string(i) + " is " + type_name(item) + ", not a mapping",
                   "write each entry as '- key: value'"));
      continue;
    }
    out.emplace_back(item, file_, p, diag_);
  }
  return out;
}

void MapReader::finish() {
  if (!node_.IsDefined() || !node_.IsMap()) return;
  std::map<std::string, int> first_line;  // yaml-cpp keeps both copies of a repeated key
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.IsScalar() ? it->first.Scalar() : std::string("?");
    const int line = it->first.Mark().line + 1;
    if (const auto seen = first_line.find(key); seen != first_line.end()) {
      diag_.add(at(it->first, key, "key written twice (first at line " + std::to_string(seen->second) + ")",
                   "remove one of them; only the first would be used"));
      continue;
    }
    first_line.emplace(key, line);
    if (known_.count(key)) continue;
    std::string best;
    std::size_t best_d = 4;  // suggest only close matches
    for (const std::string& k : known_) {
      const std::size_t d = edit_distance(key, k);
      if (d < best_d) {
        best_d = d;
        best = k;
      }
    }
    std::string fix;
    if (!best.empty()) {
      fix = "did you mean '" + best + "'?";
    } else {
      std::string list;
      for (const std::string& k : known_) list += (list.empty() ? "" : ", ") + k;
      fix = "known keys here: " + list;
    }
    diag_.add(at(it->first, key, "unknown key", fix));
  }
}

}  // namespace np::yaml
