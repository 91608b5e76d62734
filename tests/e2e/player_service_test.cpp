// The player as a kiosk service (issue 21): the health line on its interval and on SIGUSR1, and
// the sd_notify messages a systemd unit's watchdog relies on, from the real headless binary.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

#include "tests/player/app/tiny_atlas.hpp"
#include "tests/support/run_command.hpp"
#include "tests/support/temp_dir.hpp"

extern char** environ;

namespace fs = std::filesystem;
using np::test::run_command;

namespace {

std::string player() { return (np::test::binary_dir() / "player" / "app" / "player").string(); }
std::string stir() { return (np::test::source_dir() / "data" / "traces" / "stir.trace").string(); }

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> health_lines(const std::string& err) {
  std::vector<std::string> out;
  std::istringstream in(err);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("player: health ", 0) == 0) out.push_back(line);
  }
  return out;
}

/// Starts `argv` in the background with stderr into `err_file` (run_command only returns output
/// once the child exits, and this child is signalled while it runs).
pid_t spawn_to_file(const std::vector<std::string>& argv, const fs::path& err_file) {
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, args[0], &fa, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  return rc == 0 ? pid : -1;
}

const std::regex kHealthLine(
    "player: health uptime_s=[0-9]+\\.[0-9] frames=[0-9]+ fps_mean=[0-9]+\\.[0-9] fps_p99=[0-9]+\\.[0-9] "
    "input=(wiimote|controller|keyboard|replay) connected=[01] resets=[0-9]+ attract_s=[0-9]+\\.[0-9] rss_kib=[0-9]+");

}  // namespace

TEST_CASE("headless, the health line comes every health_interval_s of trace time", "[e2e][player][health]") {
  np::test::TempDir dir("player-health");
  const fs::path atlas = np::test::write_tiny_atlas(dir / "atlas");
  const fs::path config = dir / "kiosk.yaml";
  std::ofstream(config) << "kiosk:\n  health_interval_s: 0.5\n";
  // 110 frames at 60 fps is 1.83 s of trace time: lines at 0.5, 1.0 and 1.5 s, however fast it ran.
  const auto r = run_command({player(), "--config", config.string(), "--atlas", atlas.string(), "--input",
                              "replay:" + stir(), "--headless", "--frames", "110", "--size", "64x64"},
                             240.0);
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const std::vector<std::string> lines = health_lines(r.err);
  REQUIRE(lines.size() == 3);
  const char* expected[] = {"uptime_s=0.5 frames=30 ", "uptime_s=1.0 frames=60 ", "uptime_s=1.5 frames=90 "};
  for (std::size_t i = 0; i < lines.size(); ++i) {
    CHECK(std::regex_match(lines[i], kHealthLine));
    CHECK(lines[i].find(expected[i]) != std::string::npos);
    CHECK(lines[i].find(" input=replay connected=1 ") != std::string::npos);
  }
  // 0 turns the periodic line off.
  std::ofstream(config) << "kiosk:\n  health_interval_s: 0\n";
  const auto off = run_command({player(), "--config", config.string(), "--atlas", atlas.string(), "--input",
                                "replay:" + stir(), "--headless", "--frames", "110", "--size", "64x64"},
                               240.0);
  REQUIRE(off.exit_code == 0);
  CHECK(health_lines(off.err).empty());
}

TEST_CASE("SIGUSR1 makes a running player print one health line and carry on", "[e2e][player][health][signal]") {
  np::test::TempDir dir("player-health-usr1");
  const fs::path atlas = np::test::write_tiny_atlas(dir / "atlas");
  const fs::path err = dir / "stderr.txt";
  // --quiet: no periodic lines, so the one there is SIGUSR1's.
  const pid_t pid = spawn_to_file({player(), "--atlas", atlas.string(), "--input", "replay:" + stir(), "--headless",
                                   "--frames", "10000000", "--size", "64x64", "--quiet"},
                                  err);
  REQUIRE(pid > 0);
  REQUIRE(np::test::wait_for_handler(pid, SIGUSR1, 30.0));
  REQUIRE(kill(pid, SIGUSR1) == 0);
  std::vector<std::string> lines;
  for (int i = 0; i < 300 && lines.empty(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    lines = health_lines(slurp(err));
  }
  // Before: SIGUSR1's default action killed the player.
  int status = 0;
  CHECK(waitpid(pid, &status, WNOHANG) == 0);
  REQUIRE(kill(pid, SIGTERM) == 0);
  REQUIRE(waitpid(pid, &status, 0) == pid);
  CHECK(WIFEXITED(status));
  REQUIRE(lines.size() == 1);
  CHECK(std::regex_match(lines[0], kHealthLine));
}

namespace {

/// A unix datagram socket bound to `path`, as systemd's NOTIFY_SOCKET is.
class NotifySocket {
 public:
  explicit NotifySocket(const fs::path& path) : path_(path) {
    fd_ = socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    std::snprintf(addr.sun_path, sizeof addr.sun_path, "%s", path.c_str());
    bound_ = fd_ >= 0 && bind(fd_, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) == 0;
  }
  ~NotifySocket() {
    if (fd_ >= 0) close(fd_);
  }
  NotifySocket(const NotifySocket&) = delete;
  NotifySocket& operator=(const NotifySocket&) = delete;
  bool bound() const { return bound_; }
  /// Every datagram queued so far, in order.
  std::vector<std::string> drain() const {
    std::vector<std::string> out;
    char buf[4096];
    for (;;) {
      const ssize_t n = recv(fd_, buf, sizeof buf, MSG_DONTWAIT);
      if (n < 0) break;
      out.emplace_back(buf, static_cast<std::size_t>(n));
    }
    return out;
  }

 private:
  fs::path path_;
  int fd_ = -1;
  bool bound_ = false;
};

long count_with(const std::vector<std::string>& msgs, const std::string& field) {
  long n = 0;
  for (const std::string& m : msgs) n += m.find(field) != std::string::npos ? 1 : 0;
  return n;
}

std::vector<std::string> headless_args(const fs::path& atlas, int frames) {
  return {player(),           "--atlas",    atlas.string(), "--input",
          "replay:" + stir(), "--headless", "--frames",     std::to_string(frames),
          "--size",           "64x64",      "--quiet"};
}

}  // namespace

TEST_CASE("under systemd the player sends READY=1, WATCHDOG=1 and STOPPING=1", "[e2e][player][notify]") {
  np::test::TempDir dir("player-notify");
  const fs::path atlas = np::test::write_tiny_atlas(dir / "atlas");
  NotifySocket sock(dir / "notify.sock");
  REQUIRE(sock.bound());
  const std::string notify = "NOTIFY_SOCKET=" + (dir / "notify.sock").string();
  const auto r = run_command(headless_args(atlas, 60), 240.0, {notify, "WATCHDOG_USEC=2000000"});
  INFO(r.err);
  REQUIRE(r.exit_code == 0);
  const std::vector<std::string> msgs = sock.drain();
  REQUIRE(msgs.size() >= 3);
  CHECK(msgs.front().find("READY=1") != std::string::npos);
  CHECK(msgs.front().find("STATUS=") != std::string::npos);
  CHECK(count_with(msgs, "READY=1") == 1);
  CHECK(count_with(msgs, "WATCHDOG=1") >= 1);
  CHECK(msgs.back().find("STOPPING=1") != std::string::npos);
  // A watchdog for another process (WATCHDOG_PID) is not this one's: readiness only.
  const auto other = run_command(headless_args(atlas, 20), 240.0, {notify, "WATCHDOG_USEC=2000000", "WATCHDOG_PID=1"});
  REQUIRE(other.exit_code == 0);
  const std::vector<std::string> only_ready = sock.drain();
  CHECK(count_with(only_ready, "READY=1") == 1);
  CHECK(count_with(only_ready, "WATCHDOG=1") == 0);
  CHECK(count_with(only_ready, "STOPPING=1") == 1);
}

TEST_CASE("SIGTERM under systemd: STOPPING=1 and exit 130 within a second", "[e2e][player][notify][signal]") {
  np::test::TempDir dir("player-notify-term");
  const fs::path atlas = np::test::write_tiny_atlas(dir / "atlas");
  NotifySocket sock(dir / "notify.sock");
  REQUIRE(sock.bound());
  const std::string notify = "NOTIFY_SOCKET=" + (dir / "notify.sock").string();
  setenv("NOTIFY_SOCKET", (dir / "notify.sock").c_str(), 1);
  const pid_t pid = spawn_to_file(headless_args(atlas, 10000000), dir / "stderr.txt");
  unsetenv("NOTIFY_SOCKET");
  REQUIRE(pid > 0);
  std::vector<std::string> msgs;
  for (int i = 0; i < 300 && count_with(msgs, "READY=1") == 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    for (std::string& m : sock.drain()) msgs.push_back(std::move(m));
  }
  REQUIRE(count_with(msgs, "READY=1") == 1);
  const np::test::Reaped r = np::test::signal_and_reap(pid, SIGTERM);
  CHECK(r.seconds < 1.0);
  CHECK(r.exit_code == 130);
  CHECK(count_with(sock.drain(), "STOPPING=1") == 1);
}
