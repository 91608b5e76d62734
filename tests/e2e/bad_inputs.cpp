#include "tests/e2e/bad_inputs.hpp"

#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "tests/player/app/tiny_atlas.hpp"
#include "tests/support/temp_dir.hpp"

namespace fs = std::filesystem;

namespace np::test {
namespace {

fs::path corpus_dir() { return source_dir() / "tests" / "bad-inputs"; }
std::string bake_exe() { return (binary_dir() / "bake" / "cli" / "bake").string(); }
std::string player_exe() { return (binary_dir() / "player" / "app" / "player").string(); }

struct Expectation {
  std::string name;  // kind/file
  int exit_code = 2;
  std::string fragment;
};

std::vector<Expectation> read_expectations() {
  std::ifstream in(corpus_dir() / "expect.tsv");
  if (!in) throw std::runtime_error("tests/bad-inputs/expect.tsv: cannot be read");
  std::vector<Expectation> out;
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    Expectation e;
    std::string code;
    if (!std::getline(fields, e.name, '\t') || !std::getline(fields, code, '\t')) {
      throw std::runtime_error("tests/bad-inputs/expect.tsv:" + std::to_string(line_no) +
                               ": want NAME<TAB>EXIT<TAB>FRAGMENT");
    }
    std::getline(fields, e.fragment);
    e.exit_code = std::stoi(code);
    if (!fs::is_regular_file(corpus_dir() / e.name)) {
      throw std::runtime_error("tests/bad-inputs/expect.tsv:" + std::to_string(line_no) + ": no such input " + e.name);
    }
    out.push_back(e);
  }
  return out;
}

std::vector<std::string> player_run(const fs::path& atlas) {
  return {player_exe(), "--atlas", atlas.string(), "--headless", "--frames", "1", "--size", "64x64", "-q"};
}

// The atlas kind's file becomes the atlas.json of its own copy of the tiny atlas; both readers
// of atlases (the player and bake info) get it.
void add_atlas_cases(const Expectation& e, const fs::path& tiny, const fs::path& work, std::vector<BadInput>& out) {
  const fs::path dir = work / ("atlas-" + fs::path(e.name).stem().string());
  fs::copy(tiny, dir, fs::copy_options::recursive);
  fs::copy_file(corpus_dir() / e.name, dir / "atlas.json", fs::copy_options::overwrite_existing);
  out.push_back({e.name + " (player)", "player", dir / "atlas.json", player_run(dir), e.exit_code, e.fragment});
  out.push_back({e.name + " (bake info)",
                 "bake",
                 dir / "atlas.json",
                 {bake_exe(), "info", dir.string()},
                 e.exit_code,
                 e.fragment});
}

BadInput corpus_case(const Expectation& e, const fs::path& tiny, const fs::path& work) {
  const fs::path file = corpus_dir() / e.name;
  const std::string kind = fs::path(e.name).parent_path().string();
  BadInput c{e.name, "bake", file, {}, e.exit_code, e.fragment};
  if (kind == "scene") {
    c.argv = {bake_exe(), "validate", file.string()};
  } else if (kind == "set") {
    c.argv = {bake_exe(), "set", file.string(), "-o", (work / ("set-" + file.stem().string())).string(), "-q"};
  } else if (kind == "config") {
    c.program = "player";
    c.argv = player_run(tiny);
    c.argv.insert(c.argv.end(), {"--config", file.string()});
  } else if (kind == "trace") {
    c.program = "player";
    c.argv = {player_exe(), "--atlas", tiny.string(), "--input", "replay:" + file.string(),
              "--headless", "--size",  "64x64",       "-q"};
  } else {
    throw std::runtime_error("tests/bad-inputs/expect.tsv: unknown kind '" + kind + "' in " + e.name);
  }
  return c;
}

// Inputs no file in the tree can be: a device that never ends, a directory, a file past the
// size cap, an atlas whose manifest is a device.
void add_generated_cases(const fs::path& tiny, const fs::path& work, std::vector<BadInput>& out) {
  const fs::path zero = "/dev/zero";
  const std::string bake = bake_exe();
  out.push_back(
      {"generated/scene-dev-zero", "bake", zero, {bake, "validate", zero.string()}, 2, "is not a regular file"});
  out.push_back(
      {"generated/scene-directory", "bake", work, {bake, "validate", work.string()}, 2, "is not a regular file"});
  const fs::path big = work / "oversized.yaml";
  { std::ofstream(big) << "scene:\n  duration_s: 2\n"; }
  fs::resize_file(big, 2u << 20);
  out.push_back(
      {"generated/scene-oversized", "bake", big, {bake, "validate", big.string()}, 2, "larger than the 1048576 bytes"});
  std::vector<std::string> config = player_run(tiny);
  config.insert(config.end(), {"--config", zero.string()});
  out.push_back({"generated/config-dev-zero", "player", zero, config, 2, "is not a regular file"});
  std::vector<std::string> trace = {player_exe(),       "--atlas",    tiny.string(), "--input",
                                    "replay:/dev/zero", "--headless", "-q"};
  out.push_back({"generated/trace-dev-zero", "player", zero, trace, 2, "is not a regular file"});
  const fs::path dev_atlas = work / "atlas-dev-zero";
  fs::copy(tiny, dev_atlas, fs::copy_options::recursive);
  fs::remove(dev_atlas / "atlas.json");
  fs::create_symlink(zero, dev_atlas / "atlas.json");
  out.push_back({"generated/atlas-dev-zero", "player", dev_atlas / "atlas.json", player_run(dev_atlas), 2,
                 "is not a regular file"});
}

}  // namespace

std::vector<BadInput> bad_input_cases(const fs::path& work) {
  const fs::path tiny = write_tiny_atlas(work / "tiny");
  std::vector<BadInput> out;
  for (const Expectation& e : read_expectations()) {
    if (fs::path(e.name).parent_path() == "atlas") add_atlas_cases(e, tiny, work, out);
    else out.push_back(corpus_case(e, tiny, work));
  }
  add_generated_cases(tiny, work, out);
  return out;
}

std::vector<std::string> unlisted_bad_inputs() {
  std::set<std::string> listed;
  for (const Expectation& e : read_expectations()) listed.insert(e.name);
  std::vector<std::string> out;
  for (const auto& entry : fs::recursive_directory_iterator(corpus_dir())) {
    if (!entry.is_regular_file() || entry.path().parent_path() == corpus_dir()) continue;
    const std::string name = fs::relative(entry.path(), corpus_dir()).generic_string();
    if (!listed.count(name)) out.push_back(name);
  }
  return out;
}

CommandResult run_bad_input(const BadInput& c) { return run_command(c.argv, 30.0); }

}  // namespace np::test
