#pragma once
/// \file input_mapper.hpp
/// The pure mapping from a frame's raw input events to what the model needs: pan motion
/// (orientation, acceleration without gravity, angular velocity) and the spatula. Live backends
/// and trace replay feed it the same events, so replay reproduces a session exactly. No device
/// includes, no clock, no allocation per frame.

#include <Eigen/Core>

#include "player/input/imu_convert.hpp"
#include "player/input/input_event.hpp"
#include "player/input/keyboard_motion.hpp"
#include "player/input/tilt_filter.hpp"

namespace np::input {

/// Everything the mapping can be tuned with (kiosk.yaml `input:` section).
struct MapperSettings {
  WiimoteCalibration wiimote;
  TiltFilterSettings filter;
  KeyboardMotionSettings keyboard;
  double pan_radius_m = 0.1625;  ///< pointer coordinates are in pan radii
  /// Analog stick (a controller's left stick): full deflection (stick_full_counts, percent) moves
  /// the spatula at stick_speed_m_s;
  /// deflections under stick_deadzone (fraction of full) are ignored, so a resting stick is still.
  double stick_full_counts = 100.0;
  double stick_speed_m_s = 0.20;
  double stick_deadzone = 0.12;
  /// An IMU source drives the pan while its last accelerometer sample is younger than this (s).
  double imu_timeout_s = 0.5;
};

/// The spatula as the model wants it (SPEC B9).
struct SpatulaCommand {
  bool active = false;                                      ///< touching the food
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();     ///< blade centre on the floor, pan frame
  double yaw_rad = 0.0;                                     ///< blade rotation about the vertical
};

/// One frame's worth of mapped input.
struct FrameInput {
  MotionEstimate motion;
  SpatulaCommand spatula;
  bool reset = false;          ///< the reset control was pressed this frame
  bool quit = false;           ///< quit was requested (Esc, window closed)
  bool activity = false;       ///< any user input this frame (for the kiosk's idle timer)
  bool imu_driving = false;    ///< the pan follows a motion controller (else the keyboard)
  int events = 0;              ///< events consumed this frame
};

/// True when `e` shows a person handling the controls: a button or pointer event, or a motion
/// sample that is not a device lying still (accelerometer off 1 g by more than 15 %, or a controller
/// rotating faster than 0.3 rad/s; uncalibrated MotionPlus rates are not trusted for this). The kiosk uses it to end attract mode.
bool is_user_activity(const InputEvent& e, const MapperSettings& settings);

class InputMapper {
 public:
  explicit InputMapper(MapperSettings settings = {});

  /// Applies one event (events must arrive in timestamp order). A Wii Remote or controller's
  /// kDisconnected hands the pan back to the keyboard (level at rest) and lets go of every held
  /// tilt, shake and spatula control and the stick, whichever device holds them: the vanished
  /// device cannot send its releases (a key still down on the keyboard acts when pressed again).
  void push(const InputEvent& e);
  /// Closes the frame that ends at input time `now_s`, `dt_s` after the previous one, and
  /// returns its mapped input. Edge flags (reset, activity) are cleared for the next frame.
  FrameInput end_frame(double now_s, double dt_s);
  /// Levels the pan and forgets filter state (the reset control).
  void reset();

  /// True while a device of `s` is connected (as reported by kConnected/kDisconnected events).
  bool connected(Source s) const { return connected_[static_cast<std::size_t>(s)]; }
  const TiltFilter& wiimote_filter() const { return wii_.filter; }
  const TiltFilter& controller_filter() const { return pad_.filter; }
  const MapperSettings& settings() const { return settings_; }

 private:
  /// One accelerometer(+gyro) device's filter state.
  struct Imu {
    TiltFilter filter;
    Eigen::Vector3d last_gyro_rad_s = Eigen::Vector3d::Zero();
    bool has_gyro = false;
    double last_accel_t_s = -1.0;
  };
  void on_accel(Imu& imu, const Eigen::Vector3d& f_pan, double t_s);
  void on_source(const InputEvent& e);
  void release_held();

  MapperSettings settings_;
  Imu wii_;
  Imu pad_;
  KeyboardMotion keyboard_;
  SpatulaCommand spatula_;
  Eigen::Vector2d stick_ = Eigen::Vector2d::Zero();  ///< stick deflection, -1..1 per axis
  std::array<bool, 4> connected_{false, false, true, false};
  bool reset_ = false;
  bool quit_ = false;
  bool activity_ = false;
  int events_ = 0;
};

}  // namespace np::input
