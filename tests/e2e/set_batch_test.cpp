// End-to-end: what a build server sees of a set bake besides the clips: `bake set --status`,
// `--clip` (one clip, as a Slurm task runs it), `--manifest-only` (the final job) and
// `--slurm --dry-run`, through the real binary on the three quick clips of tests/slurm/fixtures.
#include <catch2/catch.hpp>

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "tests/support/run_command.hpp"
#include "tests/support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using np::test::run_command;

std::string bake() { return (np::test::binary_dir() / "bake/cli/bake").string(); }
/// Three quick clips: rest, swing, third (the Slurm test's set has a slow one it can cancel).
std::string tiny_set() { return (np::test::source_dir() / "tests/slurm/fixtures/quick-set.yaml").string(); }

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The status line of `clip` in `bake set --status` output.
std::string status_line(const std::string& out, const std::string& clip) {
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(clip + ": ", 0) == 0) return line;
  }
  return "";
}

}  // namespace

TEST_CASE("bake set --status: a failed clip's one-line error, and set.json held back", "[e2e][set][batch]") {
  const np::test::TempDir dir("set-status");
  const fs::path out = dir / "out";
  // A file where swing's atlas directory goes makes its render fail after a complete simulation.
  fs::create_directories(out / "swing");
  dir.write("out/swing/atlas", "not a directory\n");
  const auto r = run_command({bake(), "set", tiny_set(), "-o", out.string(), "-q", "--jobs", "1"});
  CHECK(r.exit_code == 2);

  const auto st = run_command({bake(), "set", "--status", out.string()});
  REQUIRE(st.exit_code == 0);
  CHECK(status_line(st.out, "rest") == "rest: complete");
  const std::string swing = status_line(st.out, "swing");
  CHECK(swing.find("swing: failed: ") == 0);
  CHECK(swing.find("exists and is not a directory") != std::string::npos);
  CHECK(swing.find("(exit 2;") != std::string::npos);
  CHECK(status_line(st.out, "third").find("third: missing") == 0);
  CHECK(st.out.find("1 of 3 clips complete; set.json not written") != std::string::npos);

  const auto js = run_command({bake(), "set", "--status", out.string(), "--progress", "json"});
  REQUIRE(js.exit_code == 0);
  std::istringstream lines(js.out);
  std::string first;
  std::getline(lines, first);
  CHECK(json::parse(first) == json{{"event", "clip"}, {"clip", "rest"}, {"state", "complete"}});

  const auto m = run_command({bake(), "set", tiny_set(), "-o", out.string(), "--manifest-only"});
  CHECK(m.exit_code == 1);
  CHECK(m.err.find("set.json not written, clips not complete: swing (failed: ") != std::string::npos);
  CHECK(m.err.find("third (not baked yet)") != std::string::npos);
  CHECK_FALSE(fs::exists(out / "set.json"));

  // Mended, the rerun bakes what is missing, clears the failure and writes set.json.
  fs::remove(out / "swing" / "atlas");
  REQUIRE(run_command({bake(), "set", tiny_set(), "-o", out.string(), "-q"}).exit_code == 0);
  CHECK_FALSE(fs::exists(out / "swing" / "bake-state.json"));
  const auto done = run_command({bake(), "set", "--status", out.string()});
  CHECK(done.out.find("3 of 3 clips complete; set.json written") != std::string::npos);
}

TEST_CASE("bake set --clip bakes one clip, and --manifest-only then writes the same set.json", "[e2e][set][batch]") {
  const np::test::TempDir dir("set-clip");
  const fs::path whole = dir / "whole";
  const fs::path parts = dir / "parts";
  REQUIRE(run_command({bake(), "set", tiny_set(), "-o", whole.string(), "-q"}).exit_code == 0);
  for (const char* clip : {"third", "rest", "swing"}) {
    const auto r = run_command(
        {bake(), "set", tiny_set(), "-o", parts.string(), "--clip", clip, "--threads", "1", "--progress", "none"});
    REQUIRE(r.exit_code == 0);
    CHECK(r.out.find(std::string("clip '") + clip + "' of") != std::string::npos);
    CHECK_FALSE(fs::exists(parts / "set.json"));
  }
  REQUIRE(run_command({bake(), "set", tiny_set(), "-o", parts.string(), "--manifest-only", "-q"}).exit_code == 0);
  CHECK(slurp(parts / "set.json") == slurp(whole / "set.json"));
  for (const char* f : {"rest/clip.h5", "swing/atlas/atlas.json", "third/clip.h5", "third/render.json"})
    CHECK(slurp(parts / f) == slurp(whole / f));
}

TEST_CASE("bake set: the batch modes' bad arguments are exit 2 with the fix", "[e2e][set][batch]") {
  const np::test::TempDir dir("set-args");
  const std::string out = (dir / "out").string();
  const auto unknown = run_command({bake(), "set", tiny_set(), "-o", out, "--clip", "nope"});
  CHECK(unknown.exit_code == 2);
  CHECK(unknown.err.find("no clip 'nope'") != std::string::npos);
  CHECK(unknown.err.find("rest, swing, third") != std::string::npos);

  const auto no_record = run_command({bake(), "set", "--status", out});
  CHECK(no_record.exit_code == 2);
  CHECK(no_record.err.find("bake-set.json") != std::string::npos);
  CHECK(no_record.err.find("give the set file") != std::string::npos);

  CHECK(run_command({bake(), "set", tiny_set(), "-o", out, "--clip", "rest", "--manifest-only"}).exit_code == 2);
  CHECK(run_command({bake(), "set", tiny_set(), "-o", out, "--slurm", "--clip", "rest"}).exit_code == 2);
  CHECK(run_command({bake(), "set", tiny_set(), "--slurm"}).exit_code == 2);
  CHECK(run_command({bake(), "set", tiny_set(), "-o", out, "--partition", "p"}).exit_code == 2);  // needs --slurm
  const auto inject =
      run_command({bake(), "set", tiny_set(), "-o", out, "--slurm", "--dry-run", "--time", "1:00\n#SBATCH --x"});
  CHECK(inject.exit_code == 2);
  CHECK(inject.err.find("--partition and --time take letters") != std::string::npos);
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("bake set --slurm: --dry-run prints the scripts and writes nothing, and no sbatch is exit 1",
          "[e2e][set][batch]") {
  const np::test::TempDir dir("set-slurm-dry");
  const fs::path out = dir / "out";
  const auto dry = run_command({bake(), "set", tiny_set(), "-o", out.string(), "--slurm", "--dry-run",
                                "--cpus-per-task", "2", "--partition", "batch", "--time", "5:00"});
  REQUIRE(dry.exit_code == 0);
  CHECK(dry.out.find("#SBATCH --array=0-2\n") != std::string::npos);
  CHECK(dry.out.find("#SBATCH --cpus-per-task=2\n") != std::string::npos);
  CHECK(dry.out.find("#SBATCH --partition=batch\n") != std::string::npos);
  CHECK(dry.out.find("#SBATCH --time=5:00\n") != std::string::npos);
  CHECK(dry.out.find("clips=(rest swing third)\n") != std::string::npos);
  CHECK(dry.out.find("--manifest-only") != std::string::npos);
  CHECK(dry.out.find("sbatch --parsable --dependency=afterany:") != std::string::npos);
  CHECK_FALSE(fs::exists(out));

  // Two clips baked already: the array holds only the third.
  REQUIRE(run_command({bake(), "set", tiny_set(), "-o", out.string(), "--clip", "rest", "-q"}).exit_code == 0);
  REQUIRE(run_command({bake(), "set", tiny_set(), "-o", out.string(), "--clip", "third", "-q"}).exit_code == 0);
  const auto rest = run_command({bake(), "set", tiny_set(), "-o", out.string(), "--slurm", "--dry-run"});
  CHECK(rest.out.find("#SBATCH --array=1\n") != std::string::npos);

  const auto none = run_command({bake(), "set", tiny_set(), "-o", out.string(), "--slurm"}, 60.0,
                                {"PATH=" + (dir / "empty-path").string()});
  CHECK(none.exit_code == 1);
  CHECK(none.err.find("sbatch is not on PATH") != std::string::npos);
}
