#pragma once
/// \file info_set.hpp
/// `bake info` on a clip set (a directory holding set.json, or set.json itself): the clips with
/// their motions, frames and sizes on disk, and the cheapest cross-clip transition of every
/// ordered clip pair.

#include <filesystem>
#include <iosfwd>

#include <nlohmann/json.hpp>

namespace np::bake {

/// True when `path` is a set directory or its set.json.
bool is_set_path(const std::filesystem::path& path);
/// The summary as JSON (`bake info --json`); throws np::UserError for a bad set.
nlohmann::json set_summary(const std::filesystem::path& path);
/// The human form of `set_summary`'s result.
void print_set_summary(const nlohmann::json& j, std::ostream& os);

}  // namespace np::bake
