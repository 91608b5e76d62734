#pragma once
/// \file wiimote_source.hpp
/// Wii Remote backend through xwiimote (the kernel's hid-wiimote driver). Thin: it only turns
/// xwiimote events into InputEvents in raw counts; all conversion lives in the pure mapping.
///
/// * Discovery and hot-plug with an xwii_monitor; while no remote is open the monitor is
///   re-created every `rescan_s` so a remote that comes back after a disconnect is found again.
/// * Opens CORE | ACCEL, plus MOTION_PLUS when the remote has one (tilt from the accelerometer
///   alone otherwise); MotionPlus zero offsets go to xwii_iface_set_mp_normalization and the
///   mapping estimates the remaining bias while the remote rests.
/// * Every call is non-blocking (poll() with a zero timeout, dispatch until -EAGAIN), so the
///   player never hangs on a device; a lost remote becomes a kDisconnected event, never an error.

#include <array>
#include <cstdint>
#include <memory>
#include <string>

#include "player/input/input_source.hpp"

struct xwii_iface;
struct xwii_monitor;

namespace np::input {

struct WiimoteSourceSettings {
  /// Zero offsets (raw counts) and calibration factor for xwii_iface_set_mp_normalization.
  std::array<std::int32_t, 3> mp_normalization{0, 0, 0};
  std::int32_t mp_calibration_factor = 0;
  double rescan_s = 2.0;  ///< how often to look for a remote while none is connected
  std::string reset_button = "home";  ///< the reset control: home, plus, minus, one or two
};

class WiimoteSource final : public InputSource {
 public:
  explicit WiimoteSource(WiimoteSourceSettings settings = {});
  ~WiimoteSource() override;
  WiimoteSource(const WiimoteSource&) = delete;
  WiimoteSource& operator=(const WiimoteSource&) = delete;

  void poll(double now_s, std::vector<InputEvent>& out) override;
  bool connected() const override { return iface_ != nullptr; }
  std::string name() const override { return has_motion_plus_ ? "Wii Remote + MotionPlus" : "Wii Remote"; }

 private:
  void rescan(double now_s);
  bool try_open(const char* syspath, double now_s, std::vector<InputEvent>& out);
  void close_device(double now_s, std::vector<InputEvent>& out);
  void dispatch(double now_s, std::vector<InputEvent>& out);

  WiimoteSourceSettings settings_;
  unsigned reset_code_;  ///< xwiimote key code of the reset button
  xwii_monitor* monitor_ = nullptr;
  xwii_iface* iface_ = nullptr;
  bool has_motion_plus_ = false;
  double last_scan_s_ = -1e9;
  double kernel_base_s_ = 0.0;  ///< kernel timestamp of the first event after opening
  double input_base_s_ = 0.0;   ///< input time at that moment
  bool have_base_ = false;
};

}  // namespace np::input
