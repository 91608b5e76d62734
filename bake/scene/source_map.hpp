#pragma once
/// \file source_map.hpp
/// Where each key of a YAML file is, so checks that run after parsing (cross-field validation)
/// can still report `file:line:column`. Keys are dotted paths with list indices:
/// "noodles.diameter_m", "tools[0].path.keyframes[2]".

#include <yaml-cpp/yaml.h>

#include <map>
#include <string>
#include <vector>

namespace np::bake {

/// Line and column (1-based) of a key's value; 0 when unknown.
struct SourcePos {
  int line = 0;
  int column = 0;
};

/// Positions of every key and list entry of one YAML document.
class SourceMap {
 public:
  /// Records every mapping key and sequence entry under `root`.
  static SourceMap of(const YAML::Node& root);

  /// Position of `path`'s value, or of its closest recorded parent ("noodles" for
  /// "noodles.mass_kg" when mass_kg is absent), or {0, 0}.
  SourcePos at(const std::string& path) const;
  /// True if `path` itself was written in the file.
  bool has(const std::string& path) const { return pos_.count(path) != 0; }

 private:
  void walk(const YAML::Node& node, const std::string& path);
  std::map<std::string, SourcePos> pos_;
};

}  // namespace np::bake
