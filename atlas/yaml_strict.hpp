#pragma once
/// \file yaml_strict.hpp
/// Strict YAML reading for scenes and player configs: the only place that knows yaml-cpp's
/// node API. Every accessor records the key it was asked for, so `finish()` can report every key
/// that nobody asked for (a typo must not pass silently), each with its line:column.

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <initializer_list>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "atlas/diagnostics.hpp"

namespace np::yaml {

/// A parsed YAML file together with its name and full text (the bake stores the text in clip.h5).
struct Document {
  std::string file;  ///< path as the user gave it, used in every diagnostic
  std::string text;  ///< the whole file, verbatim
  YAML::Node root;   ///< the parsed root node
};

/// Bounds on every file read here (scenes, sets, kiosk configs): larger files, deeper nesting and
/// any alias are errors, so a hostile file costs a bounded time and memory.
inline constexpr std::size_t kMaxBytes = 1 << 20;  ///< 1 MiB; the largest shipped config is 6 kB
inline constexpr int kMaxDepth = 64;               ///< mappings and lists inside each other

/// Reads and parses `path`. On a missing file, one that is not a regular file, an empty or
/// comment-only one, a syntax error or a bound exceeded (kMaxBytes, kMaxDepth, an alias) adds one
/// diagnostic (with line:column where there is a place) and returns nullopt.
std::optional<Document> load_file(const std::string& path, Diagnostics& diag);

/// Parses `text` as if it were the file `name` (tests and inline scenes).
std::optional<Document> load_string(const std::string& text, const std::string& name, Diagnostics& diag);

/// Closed or open bounds for a number. Defaults accept every finite value.
struct Range {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_exclusive = false;  ///< true: value must be > min, not >= min
  bool max_exclusive = false;  ///< true: value must be < max, not <= max

  static Range positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static Range non_negative() { return {0.0, std::numeric_limits<double>::infinity(), false, false}; }
  static Range unit() { return {0.0, 1.0, false, false}; }  ///< [0, 1]
  static Range at_least(double lo) { return {lo, std::numeric_limits<double>::infinity(), false, false}; }
  static Range between(double lo, double hi) { return {lo, hi, false, false}; }
  bool contains(double v) const;
  std::string describe() const;  ///< e.g. "> 0" or "in [0, 1]"
};

/// A view on one YAML mapping that reports problems into a shared `Diagnostics`.
/// An absent mapping reads as empty, so every key takes its documented default.
class MapReader {
 public:
  /// `path` is the dotted key path of this mapping ("" for the root).
  MapReader(YAML::Node node, std::string file, std::string path, Diagnostics& diag);

  /// True if `key` is present in the mapping (and records it as known).
  bool has(const std::string& key);

  /// A finite number in `range`; `fallback` if absent. Wrong types and out-of-range values are
  /// reported and the fallback returned.
  double number(const std::string& key, double fallback, Range range = {});
  /// Like `number` but the key must be present.
  double required_number(const std::string& key, Range range = {});
  /// An integer in [min, max].
  std::int64_t integer(const std::string& key, std::int64_t fallback,
                       std::int64_t min = std::numeric_limits<std::int64_t>::min(),
                       std::int64_t max = std::numeric_limits<std::int64_t>::max());
  /// A boolean (`true`/`false`).
  bool boolean(const std::string& key, bool fallback);
  /// A string scalar.
  std::string string(const std::string& key, const std::string& fallback);
  /// A string that must be one of `allowed`.
  std::string choice(const std::string& key, const std::string& fallback,
                     std::initializer_list<std::string_view> allowed);
  /// A sequence of exactly `count` numbers (any length if count < 0), each in `range`.
  std::vector<double> numbers(const std::string& key, std::vector<double> fallback, int count = -1,
                              Range range = {});
  /// A nested mapping (empty if absent; reported if present but not a mapping).
  MapReader map(const std::string& key);
  /// A sequence of mappings (empty if absent).
  std::vector<MapReader> maps(const std::string& key);
  /// A sequence of sequences of numbers, each of length `inner` (keyframes, colour lists).
  std::vector<std::vector<double>> number_rows(const std::string& key, int inner, Range range = {});

  /// Reports `message` at `key`'s value (or at this mapping if the key is absent).
  void error(const std::string& key, const std::string& message, const std::string& fix);
  /// Reports every key present in the mapping that no accessor asked for, suggesting the
  /// closest known key. Call once, after reading every key.
  void finish();

  const std::string& path() const { return path_; }
  const std::string& file() const { return file_; }
  Diagnostics& diagnostics() { return diag_; }

 private:
  std::string key_path(const std::string& key) const;
  Diagnostic at(const YAML::Node& where, const std::string& key, std::string message, std::string fix) const;
  YAML::Node lookup(const std::string& key);

  YAML::Node node_;
  std::string file_;
  std::string path_;
  Diagnostics& diag_;
  std::set<std::string> known_;
};

/// Levenshtein distance, used to suggest the key a typo meant.
std::size_t edit_distance(std::string_view a, std::string_view b);

}  // namespace np::yaml
