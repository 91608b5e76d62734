#pragma once
/// \file data_paths.hpp
/// Finding the shipped data (the default atlas, demo traces) without being told: $NP_DATA_DIR,
/// then an installed share directory next to the executable (<prefix>/bin/player ->
/// <prefix>/share/noodlepan), then, for a program run from its build tree only, the source
/// tree this build was configured from.

#include <filesystem>
#include <vector>

namespace np::app {

/// Candidate data directories, in the order they are tried.
std::vector<std::filesystem::path> data_dir_candidates();
/// The first candidate that exists, or the first candidate if none does (so errors name it).
std::filesystem::path data_dir();
/// The default atlas directory: data_dir() / "atlas".
std::filesystem::path default_atlas_dir();
/// What the player plays without --atlas: data_dir() / "set" when it holds a set.json (the
/// shipped clip set), else default_atlas_dir().
std::filesystem::path default_set_dir();

}  // namespace np::app
