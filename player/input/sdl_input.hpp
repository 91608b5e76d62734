#pragma once
/// \file sdl_input.hpp
/// Keyboard, mouse and SDL game-controller motion sensors, read from the one SDL event queue.
/// Thin like every backend: SDL events become InputEvents in SDL's own units (m/s^2, rad/s,
/// pan coordinates for the mouse); the pure mapping does the rest.
///
/// Keys: arrows / WASD tilt, Space shakes, R (configurable) resets, Esc quits. Mouse: the spatula follows the
/// pointer while the left button is held, the wheel turns it. Controllers: the first one with an
/// accelerometer is opened (SDL_GameControllerSetSensorEnabled for ACCEL and GYRO); A = spatula,
/// X = shake, Back/Guide = reset, d-pad tilts. Hot-plug through SDL's device events.

#include <Eigen/Core>

#include <functional>
#include <optional>

#include "player/input/input_source.hpp"

struct _SDL_GameController;

namespace np::input {

/// Maps a window pixel to pan coordinates in pan radii (x right, y away), or nullopt when the
/// pixel does not look at the pan floor. The view provides it (it knows the camera).
using PointerToPan = std::function<std::optional<Eigen::Vector2d>(int x_px, int y_px)>;

class SdlInput final : public InputSource {
 public:
  /// Needs SDL initialised with SDL_INIT_EVENTS (and SDL_INIT_GAMECONTROLLER for controllers).
  /// `use_controllers`: open motion controllers (the "controller" backend).
  /// `reset_key`: SDL key name of the reset control ("r", "home", "backspace", ...).
  SdlInput(PointerToPan pointer_to_pan, bool use_controllers, const std::string& reset_key = "r");
  ~SdlInput() override;
  SdlInput(const SdlInput&) = delete;
  SdlInput& operator=(const SdlInput&) = delete;

  /// Drains the SDL event queue (non-blocking).
  void poll(double now_s, std::vector<InputEvent>& out) override;
  bool connected() const override { return !use_controllers_ || controller_ != nullptr; }
  std::string name() const override;

 private:
  void open_first_controller(double now_s, std::vector<InputEvent>& out);

  PointerToPan pointer_to_pan_;
  bool use_controllers_;
  int reset_key_;  ///< SDL_Keycode
  _SDL_GameController* controller_ = nullptr;
  int controller_id_ = -1;
  double yaw_rad_ = 0.0;
  Eigen::Vector2d pointer_ = Eigen::Vector2d::Zero();
  double sensor_base_s_ = 0.0;  ///< first sensor timestamp after opening, s
  double input_base_s_ = 0.0;   ///< input time at that moment
  bool have_sensor_base_ = false;
};

}  // namespace np::input
