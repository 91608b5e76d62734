#pragma once
/// \file random_visitor.hpp
/// A seeded random visitor for the soak: episodes of rest, tilt, shake, stirring and keyboard
/// play, resets and a motion controller that vanishes and comes back, produced as the real
/// backends produce them (input_event.hpp): a Wii Remote's raw accelerometer and MotionPlus
/// counts at 100 Hz, or an SDL controller's m/s^2 and rad/s at 200 Hz, logical buttons, the
/// mouse pointer and the left stick, kConnected / kDisconnected. Deterministic for a seed (our
/// own SplitMix64, no std distributions), allocation-free after construction.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <vector>

#include "player/input/imu_convert.hpp"
#include "player/input/input_event.hpp"

namespace np::soak {

/// How the visitor behaves; the defaults mix every input the kiosk sees.
struct VisitorSettings {
  std::uint64_t seed = 1;
  double episode_min_s = 0.5;         ///< shortest episode (rest, tilt, shake, stir, keys)
  double episode_max_s = 6.0;         ///< longest episode
  double max_tilt_deg = 50.0;         ///< steepest tilt of an ordinary tilt episode
  double flip_probability = 0.03;     ///< share of tilt episodes that turn the pan upside down
  double max_shake_m_s2 = 25.0;       ///< strongest shake acceleration amplitude
  double reset_mean_s = 45.0;         ///< mean time between presses of the reset control
  double replug_mean_s = 60.0;        ///< mean time between the controller vanishing
  double unplugged_max_s = 3.0;       ///< longest time it stays away
  input::WiimoteCalibration wiimote;  ///< what the visitor's Wii Remote counts are converted with
};

/// What the visitor did so far (for the soak's report).
struct VisitorCounts {
  long resets = 0;
  long unplugs = 0;
  long replugs = 0;
  long episodes = 0;
};

class RandomVisitor {
 public:
  explicit RandomVisitor(VisitorSettings settings = {});

  /// Appends, in timestamp order, every event in (previous call's now_s, now_s].
  void events_until(double now_s, std::vector<input::InputEvent>& out);
  const VisitorCounts& counts() const { return counts_; }

  /// True while the motion controller is away (unplugged, not yet back).
  bool controller_away() const { return !plugged_; }
  /// True when the pan must be following the controller at input time `now_s`: it has been back
  /// for half a second and no tilt or shake key has been held for as long (a held key drives).
  bool pan_with_controller(double now_s) const;
  /// True while the visitor holds the spatula down (with the mouse or the controller).
  bool spatula_held() const { return spatula_held_; }

 private:
  enum class Episode { kRest, kTilt, kShake, kStir, kKeys };
  enum class Device { kWiimote, kController };

  double uniform(double lo, double hi);
  double exponential(double mean_s);
  void start_episode(double t_s, std::vector<input::InputEvent>& out);
  void end_episode(double t_s, std::vector<input::InputEvent>& out);
  void press_keys(double t_s, std::vector<input::InputEvent>& out);
  void move_spatula(double t_s, double dt_s, std::vector<input::InputEvent>& out);
  void plug(double t_s, std::vector<input::InputEvent>& out);
  void unplug(double t_s, std::vector<input::InputEvent>& out);
  void press_reset(double t_s, std::vector<input::InputEvent>& out);
  void advance_pan(double t_s, double dt_s);
  void emit_samples(double t_s, double dt_s, std::vector<input::InputEvent>& out);
  void tick(double t_s, std::vector<input::InputEvent>& out);

  VisitorSettings settings_;
  VisitorCounts counts_;
  std::uint64_t rng_;
  long tick_ = 0;  ///< 200 Hz sample clock
  double episode_end_s_ = 0.0;
  double next_reset_s_ = 0.0;
  double next_unplug_s_ = 0.0;
  double replug_at_s_ = -1.0;      ///< >= 0 while the controller is away
  double plugged_s_ = 0.0;         ///< when the controller last came
  double keys_released_s_ = -1e9;  ///< when the last tilt or shake key was let go (or dropped)
  bool reset_held_ = false;
  Episode episode_ = Episode::kRest;
  Device device_ = Device::kController;
  bool plugged_ = false;
  // The pan's true motion, from which the device readings are made.
  Eigen::Quaterniond pan_ = Eigen::Quaterniond::Identity();  ///< pan -> world
  Eigen::Vector2d tilt_target_rad_{0.0, 0.0};                ///< roll (about +y), pitch (about +x)
  Eigen::Vector2d tilt_rad_{0.0, 0.0};
  double tilt_rate_rad_s_ = 1.0;
  double yaw_rad_ = 0.0;
  double shake_amp_m_s2_ = 0.0;
  double shake_hz_ = 3.0;
  Eigen::Vector2d shake_dir_{1.0, 0.0};
  Eigen::Vector3d rate_pan_rad_s_ = Eigen::Vector3d::Zero();    ///< body-frame angular velocity
  Eigen::Vector3d accel_world_m_s2_ = Eigen::Vector3d::Zero();  ///< the shake, gravity excluded
  Eigen::Vector3d gyro_bias_counts_ = Eigen::Vector3d::Zero();  ///< this remote's MotionPlus offset
  bool has_gyro_ = true;
  // The spatula.
  bool spatula_held_ = false;
  bool spatula_from_device_ = false;  ///< held with the controller's button rather than the mouse
  bool use_stick_ = false;
  double stir_phase_ = 0.0;
  double stir_hz_ = 0.5;
  double stir_radius_ = 0.5;      ///< pan radii
  int key_ = -1;                  ///< tilt/shake key held in a kKeys episode, -1 = none
  bool key_from_device_ = false;  ///< held on the controller (d-pad, X) rather than the keyboard
};

}  // namespace np::soak
