#include "player/app/health.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <cstdlib>

namespace np::app {
namespace {

volatile std::sig_atomic_t g_health_requested = 0;

extern "C" void on_health_signal(int) { g_health_requested = 1; }

}  // namespace

std::size_t format_health_line(const HealthFigures& f, HealthLine& out) {
  const int n = std::snprintf(
      out.data(), out.size(),
      "player: health uptime_s=%.1f frames=%ld fps_mean=%.1f fps_p99=%.1f input=%s connected=%d "
      "resets=%ld attract_s=%.1f rss_kib=%ld\n",
      f.uptime_s, f.frames, f.fps_mean, f.fps_p99, f.input, f.connected ? 1 : 0, f.resets, f.attract_s, f.rss_kib);
  if (n < 0) {
    out[0] = '\0';
    return 0;
  }
  // A truncated line still ends in a newline, so the journal never joins it with the next.
  const auto len = std::min(static_cast<std::size_t>(n), out.size() - 1);
  if (len > 0) out[len - 1] = '\n';
  return len;
}

long resident_kib() {
  // read(2) into a stack buffer rather than an ifstream: no allocation on the frame loop's thread.
  const int fd = ::open("/proc/self/statm", O_RDONLY | O_CLOEXEC);
  if (fd < 0) return -1;
  char buf[128];
  const ssize_t n = ::read(fd, buf, sizeof buf - 1);
  ::close(fd);
  if (n <= 0) return -1;
  buf[n] = '\0';
  long size_pages = 0;
  long resident_pages = 0;
  if (std::sscanf(buf, "%ld %ld", &size_pages, &resident_pages) != 2) return -1;
  return resident_pages * (::sysconf(_SC_PAGESIZE) / 1024);
}

void install_health_signal() {
  struct sigaction sa {};
  sa.sa_handler = on_health_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  sigaction(SIGUSR1, &sa, nullptr);
}

bool take_health_request() {
  if (g_health_requested == 0) return false;
  g_health_requested = 0;
  return true;
}

bool HealthSchedule::due(double now_s) {
  // A microsecond's slack: trace time is a sum of 1/fps steps, which lands just short of 0.5 s.
  constexpr double kSlack_s = 1e-6;
  if (interval_s_ <= 0.0 || now_s + kSlack_s < next_s_) return false;
  // Skip missed slots after a stall: one line, then the next slot after now.
  while (next_s_ <= now_s + kSlack_s) next_s_ += interval_s_;
  return true;
}

}  // namespace np::app
