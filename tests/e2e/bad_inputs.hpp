#pragma once
/// \file bad_inputs.hpp
/// The bad-input corpus (tests/bad-inputs/): every file there, and a few made at run time (a
/// device, a directory, an oversized file), fed to the program that reads that kind of input.
/// The corpus test asserts each outcome; bench_bad_inputs prints each one's time and memory.
///
/// tests/bad-inputs/<kind>/<file> with <kind> one of
///   scene   bake validate FILE
///   set     bake set FILE -o DIR (nothing may be written)
///   config  player --config FILE (headless, one frame, the tests' tiny atlas)
///   trace   player --input replay:FILE (headless, the tiny atlas)
///   atlas   FILE as the atlas.json of a copy of the tiny atlas: player --atlas and bake info
/// and tests/bad-inputs/expect.tsv naming, per file, the exit code and a fragment of the error.

#include <filesystem>
#include <string>
#include <vector>

#include "tests/support/run_command.hpp"

namespace np::test {

/// One input, how it is run, and what must come of it.
struct BadInput {
  std::string name;            ///< "scene/empty.yaml", or "generated/scene-dev-zero"
  std::string program;         ///< "bake" or "player"
  std::filesystem::path file;  ///< the path the program is given (its error must name it)
  std::vector<std::string> argv;
  int exit_code = 2;     ///< expected
  std::string fragment;  ///< expected somewhere in stderr ("" for an accepted input)
};

/// Every case, the corpus's then the generated ones, with files and atlases set up under `work`.
/// Throws std::runtime_error naming the line when expect.tsv is malformed or names a missing file.
std::vector<BadInput> bad_input_cases(const std::filesystem::path& work);

/// Files under tests/bad-inputs/<kind>/ that expect.tsv does not name (the corpus must not grow
/// an input nobody checks).
std::vector<std::string> unlisted_bad_inputs();

/// Runs one case (30 s at most).
CommandResult run_bad_input(const BadInput& c);

}  // namespace np::test
