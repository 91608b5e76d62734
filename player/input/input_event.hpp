#pragma once
/// \file input_event.hpp
/// The one currency of the input layer: every device backend (Wii Remote, SDL game controller,
/// keyboard/mouse) and the trace replayer turn what they read into `InputEvent`s in *device
/// units*; the pure mapping (input_mapper.hpp) turns a frame's events into pan motion. A trace
/// (trace.hpp) is exactly the list of events with their timestamps, so replay runs the same
/// mapping code as a live device.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace np::input {

/// What an event carries. Values are raw device units, converted only in the pure mapping.
enum class EventKind : std::uint8_t {
  kWiiAccel,      ///< v = Wii Remote accelerometer, raw counts centred on 0 (x, y, z)
  kWiiGyro,       ///< v = MotionPlus angular rate, raw counts (x, y, z), zero offset uncalibrated
  kPadAccel,      ///< v = SDL controller accelerometer, m/s^2 incl. gravity, SDL axes
  kPadGyro,       ///< v = SDL controller gyro, rad/s, SDL axes
  kButton,        ///< code = Button, down = pressed/released
  kPointer,       ///< v = (x, y) spatula position in pan radii (-1..1, +x right, +y away), v[2] = yaw rad
  kConnected,     ///< code = Source: a device became available
  kDisconnected,  ///< code = Source: a device went away (battery, range, unplugged)
  kStick,         ///< v = (x, y) analog stick deflection in percent of full (+x right, +y away); steers the spatula
};

/// Logical buttons. Keyboard keys, Wii Remote buttons and controller buttons map onto these in
/// the backends, so traces do not depend on which device produced them.
enum class Button : std::uint8_t {
  kTiltLeft,   ///< keyboard Left / A
  kTiltRight,  ///< keyboard Right / D
  kTiltAway,   ///< keyboard Up / W: far side of the pan goes down
  kTiltNear,   ///< keyboard Down / S: near side goes down
  kShake,      ///< keyboard Space: shake the pan left-right
  kSpatula,    ///< mouse left button / Wii B: the spatula touches the food while held
  kReset,      ///< R key / Wii Home: reset the food
  kQuit,       ///< Esc / window close
  kCount
};

/// Which backend an event came from (for kConnected / kDisconnected and status lines).
enum class Source : std::uint8_t { kWiimote, kController, kKeyboard, kReplay };

/// One input sample with its timestamp (seconds since the player started reading input).
struct InputEvent {
  double t_s = 0.0;
  EventKind kind = EventKind::kButton;
  std::array<double, 3> v{0.0, 0.0, 0.0};
  int code = 0;       ///< Button or Source, depending on kind
  bool down = false;  ///< kButton: pressed (true) or released
};

/// Stable names used in trace files ("wii_accel", "button", ...).
std::string_view to_string(EventKind k);
std::string_view to_string(Button b);
std::string_view to_string(Source s);
std::optional<EventKind> event_kind_from_string(std::string_view s);
std::optional<Button> button_from_string(std::string_view s);
std::optional<Source> source_from_string(std::string_view s);

/// Shorthands for building events (backends, tests, scripted traces).
InputEvent button_event(double t_s, Button b, bool down);
InputEvent vector_event(double t_s, EventKind kind, double x, double y, double z);
/// A kConnected / kDisconnected event for `source`.
InputEvent source_event(double t_s, EventKind kind, Source source);

}  // namespace np::input
