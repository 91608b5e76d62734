#pragma once
/// \file input_source.hpp
/// A device backend: polled once per frame, never blocks, appends what it read as events.
/// Backends: ReplaySource (trace), WiimoteSource (xwiimote), SdlInput (keyboard, mouse and SDL
/// game controllers, one SDL event pump).

#include <string>
#include <vector>

#include "player/input/input_event.hpp"

namespace np::input {

class InputSource {
 public:
  virtual ~InputSource() = default;
  /// Appends every event that arrived up to input time `now_s` (non-blocking).
  virtual void poll(double now_s, std::vector<InputEvent>& out) = 0;
  /// True while a device is connected (replay and keyboard: always).
  virtual bool connected() const = 0;
  /// Short human name for status lines ("Wii Remote", "replay tilt_left.trace").
  virtual std::string name() const = 0;
};

}  // namespace np::input
