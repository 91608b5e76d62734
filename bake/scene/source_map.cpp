#include "bake/scene/source_map.hpp"

namespace np::bake {
namespace {

SourcePos pos_of(const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  return m.line >= 0 ? SourcePos{m.line + 1, m.column + 1} : SourcePos{};
}

}  // namespace

SourceMap SourceMap::of(const YAML::Node& root) {
  SourceMap m;
  m.walk(root, "");
  return m;
}

void SourceMap::walk(const YAML::Node& node, const std::string& path) {
  if (!path.empty()) pos_[path] = pos_of(node);
  if (node.IsMap()) {
    for (auto it = node.begin(); it != node.end(); ++it) {
      if (!it->first.IsScalar()) continue;
      const std::string key = it->first.Scalar();
      const std::string child = path.empty() ? key : path + "." + key;
      if (pos_.count(child)) continue;  // a repeated key: readers see the first one
      walk(it->second, child);
    }
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) walk(node[i], path + "[" + std::to_string(i) + "]");
  }
}

SourcePos SourceMap::at(const std::string& path) const {
  std::string p = path;
  while (!p.empty()) {
    const auto it = pos_.find(p);
    if (it != pos_.end()) return it->second;
    const std::size_t cut = p.find_last_of(".[");
    if (cut == std::string::npos) break;
    p.resize(cut);
  }
  return {};
}

}  // namespace np::bake
