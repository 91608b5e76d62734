#include "player/app/service_notify.hpp"

#include <systemd/sd-daemon.h>

#include <cstdio>
#include <cstdlib>

namespace np::app {

ServiceNotifier::ServiceNotifier() {
  const char* socket = std::getenv("NOTIFY_SOCKET");
  enabled_ = socket != nullptr && *socket != '\0';
  if (!enabled_) return;
  std::uint64_t usec = 0;
  // > 0 only when WATCHDOG_USEC is set and WATCHDOG_PID (if set) is this process.
  if (sd_watchdog_enabled(0, &usec) > 0) watchdog_usec_ = usec;
}

ServiceNotifier::~ServiceNotifier() {
  if (enabled_ && ready_) sd_notify(0, "STOPPING=1\nSTATUS=stopping");
}

void ServiceNotifier::frame_presented(std::chrono::steady_clock::time_point now, const char* status_text) {
  if (!enabled_) return;
  if (!ready_) {
    char msg[256];
    std::snprintf(msg, sizeof msg, "READY=1\nSTATUS=%s", status_text);
    sd_notify(0, msg);
    ready_ = true;
  }
  if (watchdog_usec_ == 0) return;
  const auto quarter = std::chrono::microseconds(watchdog_usec_ / 4);
  if (last_ping_ != std::chrono::steady_clock::time_point{} && now - last_ping_ < quarter) return;
  sd_notify(0, "WATCHDOG=1");
  last_ping_ = now;
}

void ServiceNotifier::status(const char* text) const {
  if (!enabled_) return;
  char msg[300];
  std::snprintf(msg, sizeof msg, "STATUS=%s", text);
  sd_notify(0, msg);
}

}  // namespace np::app
