#pragma once
/// \file sweep_key.hpp
/// The dotted scene keys a sweep overrides ("noodles.bend_stiffness", "tools[0].path.period_s"),
/// shared by the sweep's expansion (sweep.cpp) and its scene generation (sweep_scene.cpp).

#include <optional>
#include <string>
#include <vector>

namespace np::bake {

/// One step of a dotted key: a mapping key `name`, or (index >= 0) a list entry.
struct SweepKeyStep {
  std::string name;
  int index = -1;
};

/// The steps of `key`: words of A-Z a-z 0-9 _ joined by '.', each followed by any number of
/// `[n]`. nullopt when `key` is not of that form ("noodles..count", "[0]", "a.").
std::optional<std::vector<SweepKeyStep>> sweep_key_steps(const std::string& key);

/// True if `inner` is a key inside `outer`: "noodles.count" and "tools[0]" are inside "noodles"
/// and "tools"; a key is not inside itself.
bool sweep_key_under(const std::string& inner, const std::string& outer);

}  // namespace np::bake
