#include "player/input/wiimote_source.hpp"

#include <poll.h>
#include <xwiimote.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>

namespace np::input {
namespace {

constexpr unsigned kBaseIfaces = XWII_IFACE_CORE | XWII_IFACE_ACCEL;

std::optional<Button> button_for(unsigned code) {
  switch (code) {
    case XWII_KEY_LEFT: return Button::kTiltLeft;
    case XWII_KEY_RIGHT: return Button::kTiltRight;
    case XWII_KEY_UP: return Button::kTiltAway;
    case XWII_KEY_DOWN: return Button::kTiltNear;
    case XWII_KEY_A: return Button::kShake;
    case XWII_KEY_B: return Button::kSpatula;
    default: return std::nullopt;
  }
}

}  // namespace

static unsigned key_code_for(const std::string& name) {
  if (name == "plus") return XWII_KEY_PLUS;
  if (name == "minus") return XWII_KEY_MINUS;
  if (name == "one") return XWII_KEY_ONE;
  if (name == "two") return XWII_KEY_TWO;
  return XWII_KEY_HOME;
}

WiimoteSource::WiimoteSource(WiimoteSourceSettings settings)
    : settings_(std::move(settings)), reset_code_(key_code_for(settings_.reset_button)) {}

WiimoteSource::~WiimoteSource() {
  if (iface_ != nullptr) xwii_iface_unref(iface_);
  if (monitor_ != nullptr) xwii_monitor_unref(monitor_);
}

void WiimoteSource::rescan(double now_s) {
  last_scan_s_ = now_s;
  if (monitor_ != nullptr) xwii_monitor_unref(monitor_);
  // poll=true: keep watching for hot-plugged remotes; direct=false: go through udevd.
  monitor_ = xwii_monitor_new(true, false);
  if (monitor_ != nullptr) xwii_monitor_get_fd(monitor_, false);  // non-blocking
}

bool WiimoteSource::try_open(const char* syspath, double now_s, std::vector<InputEvent>& out) {
  xwii_iface* dev = nullptr;
  if (xwii_iface_new(&dev, syspath) != 0 || dev == nullptr) return false;
  xwii_iface_watch(dev, true);
  const unsigned available = xwii_iface_available(dev);
  const bool mp = (available & XWII_IFACE_MOTION_PLUS) != 0;
  if (xwii_iface_open(dev, kBaseIfaces | (mp ? static_cast<unsigned>(XWII_IFACE_MOTION_PLUS) : 0u)) != 0 &&
      xwii_iface_open(dev, kBaseIfaces) != 0) {
    xwii_iface_unref(dev);
    return false;
  }
  iface_ = dev;
  has_motion_plus_ = (xwii_iface_opened(dev) & XWII_IFACE_MOTION_PLUS) != 0;
  if (has_motion_plus_) {
    const auto& n = settings_.mp_normalization;
    xwii_iface_set_mp_normalization(dev, n[0], n[1], n[2], settings_.mp_calibration_factor);
  }
  have_base_ = false;
  out.push_back(source_event(now_s, EventKind::kConnected, Source::kWiimote));
  return true;
}

void WiimoteSource::close_device(double now_s, std::vector<InputEvent>& out) {
  xwii_iface_unref(iface_);
  iface_ = nullptr;
  has_motion_plus_ = false;
  out.push_back(source_event(now_s, EventKind::kDisconnected, Source::kWiimote));
  last_scan_s_ = -1e9;  // look again at once: a remote that re-pairs shows up as a new device
}

void WiimoteSource::dispatch(double now_s, std::vector<InputEvent>& out) {
  pollfd pfd{xwii_iface_get_fd(iface_), POLLIN, 0};
  if (::poll(&pfd, 1, 0) < 0) return;
  if ((pfd.revents & (POLLHUP | POLLERR | POLLNVAL)) != 0) {
    close_device(now_s, out);
    return;
  }
  xwii_event ev{};
  for (;;) {
    const int r = xwii_iface_dispatch(iface_, &ev, sizeof ev);
    if (r == -EAGAIN) return;
    if (r != 0) {  // -ENODEV and friends: the remote went away (battery, range)
      close_device(now_s, out);
      return;
    }
    // Kernel timestamps keep the spacing between samples exact; anchor them to input time.
    const double kt = static_cast<double>(ev.time.tv_sec) + 1e-6 * static_cast<double>(ev.time.tv_usec);
    if (!have_base_) {
      kernel_base_s_ = kt;
      input_base_s_ = now_s;
      have_base_ = true;
    }
    const double t = std::min(now_s, input_base_s_ + (kt - kernel_base_s_));
    const auto& a = ev.v.abs[0];
    switch (ev.type) {
      case XWII_EVENT_ACCEL:
        out.push_back(vector_event(t, EventKind::kWiiAccel, a.x, a.y, a.z));
        break;
      case XWII_EVENT_MOTION_PLUS:
        out.push_back(vector_event(t, EventKind::kWiiGyro, a.x, a.y, a.z));
        break;
      case XWII_EVENT_KEY:
        if (ev.v.key.state == 2) break;  // auto-repeat
        if (ev.v.key.code == reset_code_) {
          out.push_back(button_event(t, Button::kReset, ev.v.key.state == 1));
        } else if (const auto b = button_for(ev.v.key.code)) {
          out.push_back(button_event(t, *b, ev.v.key.state == 1));
        }
        break;
      case XWII_EVENT_WATCH:
        // An extension came or went (e.g. MotionPlus unplugged) or the kernel closed our fd.
        if ((xwii_iface_opened(iface_) & XWII_IFACE_ACCEL) == 0) {
          close_device(now_s, out);
          return;
        }
        has_motion_plus_ = (xwii_iface_opened(iface_) & XWII_IFACE_MOTION_PLUS) != 0;
        break;
      default:
        break;
    }
  }
}

void WiimoteSource::poll(double now_s, std::vector<InputEvent>& out) {
  if (iface_ == nullptr) {
    if (monitor_ == nullptr || now_s - last_scan_s_ >= settings_.rescan_s) rescan(now_s);
    if (monitor_ == nullptr) return;  // no udev here: stay disconnected, try again later
    while (char* path = xwii_monitor_poll(monitor_)) {
      const bool opened = iface_ == nullptr && try_open(path, now_s, out);
      std::free(path);
      (void)opened;
    }
  }
  if (iface_ != nullptr) dispatch(now_s, out);
}

}  // namespace np::input
