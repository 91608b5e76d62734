#pragma once
/// \file keyboard_motion.hpp
/// Pure mapping from held keys to pan motion, so anyone can work the pan at a desk: arrow keys
/// (or WASD) tilt the pan towards a target angle at a limited rate and ease it back when released;
/// Space shakes it left-right with a sinusoidal acceleration.

#include <array>

#include "player/input/input_event.hpp"
#include "player/input/tilt_filter.hpp"

namespace np::input {

struct KeyboardMotionSettings {
  double max_tilt_deg = 30.0;      ///< tilt reached while a tilt key is held
  double tilt_rate_deg_s = 90.0;   ///< how fast the pan tilts towards the target and back
  double shake_hz = 3.0;           ///< shake frequency while Space is held
  double shake_accel_m_s2 = 12.0;  ///< shake acceleration amplitude (world x)
};

/// Keyboard state -> MotionEstimate, advanced once per frame.
class KeyboardMotion {
 public:
  explicit KeyboardMotion(KeyboardMotionSettings s = {}) : settings_(s) {}

  /// Records a press or release of a tilt/shake button (other buttons are ignored).
  void set_button(Button b, bool down);
  /// Advances by `dt_s` and returns the pan motion for this frame.
  const MotionEstimate& advance(double dt_s);
  /// True while any tilt or shake key is held or the pan has not eased back to level yet.
  bool active() const;
  /// Releases every key and levels the pan at once.
  void reset();

  const MotionEstimate& estimate() const { return estimate_; }
  /// Current roll (about pan +y, positive = right side down) and pitch (about +x, positive = far
  /// side up), radians.
  double roll_rad() const { return roll_rad_; }
  double pitch_rad() const { return pitch_rad_; }

 private:
  KeyboardMotionSettings settings_;
  std::array<bool, static_cast<int>(Button::kCount)> held_{};
  MotionEstimate estimate_;
  double roll_rad_ = 0.0;
  double pitch_rad_ = 0.0;
  double shake_phase_ = 0.0;  ///< radians, advances only while shaking
};

}  // namespace np::input
