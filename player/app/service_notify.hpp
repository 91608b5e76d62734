#pragma once
/// \file service_notify.hpp
/// The player's side of a systemd Type=notify unit with a watchdog (issue 21,
/// packaging/systemd/noodlepan-player.service): READY=1 once the first frame is presented,
/// WATCHDOG=1 from the frame loop (so a hung render loop misses it and systemd restarts the
/// player), STOPPING=1 on the way out, STATUS=... for `systemctl status`. Without NOTIFY_SOCKET
/// every call is a no-op.

#include <chrono>
#include <cstdint>

namespace np::app {

class ServiceNotifier {
 public:
  /// Reads NOTIFY_SOCKET and WATCHDOG_USEC (sd_watchdog_enabled) once.
  ServiceNotifier();
  /// Sends STOPPING=1 if READY=1 was sent.
  ~ServiceNotifier();
  ServiceNotifier(const ServiceNotifier&) = delete;
  ServiceNotifier& operator=(const ServiceNotifier&) = delete;

  /// After a presented frame: the first sends READY=1 with `status`, every later one a WATCHDOG=1
  /// once a quarter of the watchdog interval has passed (systemd's limit is the whole of it).
  void frame_presented(std::chrono::steady_clock::time_point now, const char* status);
  /// STATUS=`text` (a short human line; the health line's figures).
  void status(const char* text) const;

  bool enabled() const { return enabled_; }
  /// The watchdog interval systemd asked for, 0 when there is none.
  std::uint64_t watchdog_usec() const { return watchdog_usec_; }

 private:
  bool enabled_ = false;
  bool ready_ = false;
  std::uint64_t watchdog_usec_ = 0;
  std::chrono::steady_clock::time_point last_ping_{};
};

}  // namespace np::app
