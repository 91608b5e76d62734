// The pieces of batch bakes that need no cluster: the Slurm scripts (bake/set/slurm.hpp), the
// per-clip run records (bake/set/set_state.hpp) and the status they give (bake/set/set_status.hpp).
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include "atlas/diagnostics.hpp"
#include "bake/set/set_file.hpp"
#include "bake/set/set_state.hpp"
#include "bake/set/set_status.hpp"
#include "bake/set/slurm.hpp"
#include "tests/support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using namespace np::bake;

LoadedSet tiny_set() {
  np::Diagnostics diag;
  std::optional<LoadedSet> ls =
      load_set((np::test::source_dir() / "tests/slurm/fixtures/tiny-set.yaml").string(), diag);
  REQUIRE(ls.has_value());
  return std::move(*ls);
}

/// A pid that is certainly not running: a child that has exited and been reaped.
long long dead_pid() {
  const pid_t pid = fork();
  if (pid == 0) _exit(0);
  int status = 0;
  waitpid(pid, &status, 0);
  return static_cast<long long>(pid);
}

bool has_line(const std::string& text, const std::string& line) {
  return text.find("\n" + line + "\n") != std::string::npos;
}

}  // namespace

TEST_CASE("slurm scripts: an array of the clips asked for, ranges compressed, the same text twice", "[set][batch]") {
  const LoadedSet ls = tiny_set();
  SlurmOptions o;
  o.cpus_per_task = 4;
  o.partition = "batch";
  const SlurmScripts a = slurm_scripts(ls, {0, 2}, "/opt/np/bin/bake", "/sets/tiny.yaml", "/data/out", o);
  CHECK(has_line(a.clips, "#SBATCH --array=0,2"));
  CHECK(has_line(a.clips, "#SBATCH --cpus-per-task=4"));
  CHECK(has_line(a.clips, "#SBATCH --partition=batch"));
  CHECK(a.clips.find("--time") == std::string::npos);  // no --time given: the partition's
  CHECK(has_line(a.clips, "clips=(rest swing slow)"));
  CHECK(a.clips.find("'/opt/np/bin/bake' set '/sets/tiny.yaml' -o '/data/out' --clip \"$clip\"") != std::string::npos);
  CHECK(a.manifest.find("--manifest-only") != std::string::npos);
  CHECK(has_line(a.manifest, "#SBATCH --output='/data/out/logs/manifest.log'"));
  CHECK(slurm_scripts(ls, {0, 2}, "/opt/np/bin/bake", "/sets/tiny.yaml", "/data/out", o).clips == a.clips);

  CHECK(has_line(slurm_scripts(ls, {0, 1, 2}, "b", "/s", "/o", o).clips, "#SBATCH --array=0-2"));
  CHECK(has_line(slurm_scripts(ls, {1}, "b", "/s", "/o", o).clips, "#SBATCH --array=1"));
  CHECK(slurm_scripts(ls, {}, "b", "/s", "/o", o).clips.empty());  // only the manifest job
}

TEST_CASE("shell_quote survives quotes and spaces", "[set][batch]") {
  CHECK(shell_quote("plain") == "'plain'");
  CHECK(shell_quote("it's a dir") == "'it'\\''s a dir'");
}

TEST_CASE("clip run records: written, read back, alive only while their process is", "[set][batch]") {
  const np::test::TempDir dir("batch-record");
  CHECK_FALSE(read_clip_record(dir.path()).has_value());
  ClipRunRecord r = this_process_record(ClipRunState::kFailed);
  r.error = "x.yaml:3:1: error: boom";
  r.exit_code = 2;
  write_clip_record(dir.path(), r);
  const std::optional<ClipRunRecord> back = read_clip_record(dir.path());
  REQUIRE(back.has_value());
  CHECK(back->state == ClipRunState::kFailed);
  CHECK(back->error == r.error);
  CHECK(back->exit_code == 2);
  CHECK(back->pid == static_cast<long long>(getpid()));
  CHECK(back->host == host_name());
  CHECK_FALSE(record_alive(*back));  // a failed bake is not running

  ClipRunRecord running = this_process_record(ClipRunState::kRunning);
  CHECK(record_alive(running));
  running.pid = dead_pid();
  CHECK_FALSE(record_alive(running));
  running.host = "another-host-entirely";
  CHECK(record_alive(running));  // another machine's process cannot be looked at

  clear_clip_record(dir.path());
  CHECK_FALSE(read_clip_record(dir.path()).has_value());

  // A damaged record (not JSON, or a field of the wrong type) reads as none, never as an error.
  dir.write(kClipStateFile, "{\"state\": \"failed\", \"pid\": \"seven\"}\n");
  CHECK_FALSE(read_clip_record(dir.path()).has_value());
  dir.write(kClipStateFile, "{\"state\": \"fail");
  CHECK_FALSE(read_clip_record(dir.path()).has_value());
  dir.write(kSetRunFile, "{\"set_file\": 3}\n");
  CHECK_FALSE(read_set_record(dir.path()).has_value());
}

TEST_CASE("set status from records: failed with its error, a dead bake, running, missing", "[set][batch]") {
  const LoadedSet ls = tiny_set();
  const np::test::TempDir dir("batch-status");
  ClipRunRecord failed = this_process_record(ClipRunState::kFailed);
  failed.error = "error: disk full";
  failed.exit_code = 3;
  fs::create_directories(dir / "rest");
  write_clip_record(dir / "rest", failed);
  ClipRunRecord gone = this_process_record(ClipRunState::kRunning);
  gone.pid = dead_pid();
  fs::create_directories(dir / "swing");
  write_clip_record(dir / "swing", gone);
  fs::create_directories(dir / "slow");
  write_clip_record(dir / "slow", this_process_record(ClipRunState::kRunning));
  dir.write("logs/rest.log", "bake: error: disk full\n");

  const SetStatus s = set_status(ls, dir.path());
  REQUIRE(s.clips.size() == 3);
  CHECK(s.clips[0].kind == ClipStatusKind::kFailed);
  CHECK(s.clips[0].detail.find("error: disk full (exit 3;") == 0);
  CHECK(s.clips[0].log == (dir / "logs" / "rest.log").string());
  CHECK(s.clips[1].kind == ClipStatusKind::kFailed);
  CHECK(s.clips[1].detail.find("ended without finishing") != std::string::npos);
  CHECK(s.clips[2].kind == ClipStatusKind::kRunning);
  CHECK_FALSE(s.manifest);

  clear_clip_record(dir / "slow");
  const SetStatus t = set_status(ls, dir.path());
  CHECK(t.clips[2].kind == ClipStatusKind::kMissing);
  CHECK(t.clips[2].detail == "not baked yet");
}
