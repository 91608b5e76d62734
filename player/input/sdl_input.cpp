#include "player/input/sdl_input.hpp"

#include <SDL.h>

#include <algorithm>
#include <numbers>

namespace np::input {
namespace {

std::optional<Button> button_for_key(SDL_Keycode k) {
  switch (k) {
    case SDLK_LEFT: case SDLK_a: return Button::kTiltLeft;
    case SDLK_RIGHT: case SDLK_d: return Button::kTiltRight;
    case SDLK_UP: case SDLK_w: return Button::kTiltAway;
    case SDLK_DOWN: case SDLK_s: return Button::kTiltNear;
    case SDLK_SPACE: return Button::kShake;
    case SDLK_ESCAPE: return Button::kQuit;
    default: return std::nullopt;
  }
}

std::optional<Button> button_for_pad(Uint8 b) {
  switch (b) {
    case SDL_CONTROLLER_BUTTON_A: return Button::kSpatula;
    case SDL_CONTROLLER_BUTTON_X: return Button::kShake;
    case SDL_CONTROLLER_BUTTON_BACK: case SDL_CONTROLLER_BUTTON_GUIDE: return Button::kReset;
    case SDL_CONTROLLER_BUTTON_DPAD_LEFT: return Button::kTiltLeft;
    case SDL_CONTROLLER_BUTTON_DPAD_RIGHT: return Button::kTiltRight;
    case SDL_CONTROLLER_BUTTON_DPAD_UP: return Button::kTiltAway;
    case SDL_CONTROLLER_BUTTON_DPAD_DOWN: return Button::kTiltNear;
    default: return std::nullopt;
  }
}

}  // namespace

SdlInput::SdlInput(PointerToPan pointer_to_pan, bool use_controllers, const std::string& reset_key)
    : pointer_to_pan_(std::move(pointer_to_pan)),
      use_controllers_(use_controllers),
      reset_key_(static_cast<int>(SDL_GetKeyFromName(reset_key.c_str()))) {
  if (reset_key_ == SDLK_UNKNOWN) reset_key_ = SDLK_r;
}

SdlInput::~SdlInput() {
  if (controller_ != nullptr) SDL_GameControllerClose(controller_);
}

std::string SdlInput::name() const {
  if (!use_controllers_) return "keyboard + mouse";
  if (controller_ == nullptr) return "game controller (none)";
  const char* n = SDL_GameControllerName(controller_);
  return n != nullptr ? n : "game controller";
}

void SdlInput::open_first_controller(double now_s, std::vector<InputEvent>& out) {
  for (int i = 0; i < SDL_NumJoysticks() && controller_ == nullptr; ++i) {
    if (!SDL_IsGameController(i)) continue;
    SDL_GameController* c = SDL_GameControllerOpen(i);
    if (c == nullptr) continue;
    if (!SDL_GameControllerHasSensor(c, SDL_SENSOR_ACCEL) ||
        SDL_GameControllerSetSensorEnabled(c, SDL_SENSOR_ACCEL, SDL_TRUE) != 0) {
      SDL_GameControllerClose(c);  // no motion sensors: no use as a pan
      continue;
    }
    if (SDL_GameControllerHasSensor(c, SDL_SENSOR_GYRO)) SDL_GameControllerSetSensorEnabled(c, SDL_SENSOR_GYRO, SDL_TRUE);
    controller_ = c;
    have_sensor_base_ = false;
    controller_id_ = SDL_JoystickInstanceID(SDL_GameControllerGetJoystick(c));
    out.push_back(source_event(now_s, EventKind::kConnected, Source::kController));
  }
}

void SdlInput::poll(double now_s, std::vector<InputEvent>& out) {
  SDL_Event ev;
  while (SDL_PollEvent(&ev) != 0) {
    switch (ev.type) {
      case SDL_QUIT:
        out.push_back(button_event(now_s, Button::kQuit, true));
        break;
      case SDL_KEYDOWN:
      case SDL_KEYUP:
        if (ev.key.repeat == 0) {
          const bool down = ev.type == SDL_KEYDOWN;
          if (ev.key.keysym.sym == reset_key_) out.push_back(button_event(now_s, Button::kReset, down));
          else if (const auto b = button_for_key(ev.key.keysym.sym)) out.push_back(button_event(now_s, *b, down));
        }
        break;
      case SDL_MOUSEMOTION:
        if (pointer_to_pan_) {
          if (const auto p = pointer_to_pan_(ev.motion.x, ev.motion.y)) {
            pointer_ = *p;
            out.push_back(vector_event(now_s, EventKind::kPointer, pointer_.x(), pointer_.y(), yaw_rad_));
          }
        }
        break;
      case SDL_MOUSEWHEEL:
        yaw_rad_ += ev.wheel.y * (std::numbers::pi / 12.0);
        out.push_back(vector_event(now_s, EventKind::kPointer, pointer_.x(), pointer_.y(), yaw_rad_));
        break;
      case SDL_MOUSEBUTTONDOWN:
      case SDL_MOUSEBUTTONUP:
        if (ev.button.button == SDL_BUTTON_LEFT) out.push_back(button_event(now_s, Button::kSpatula, ev.type == SDL_MOUSEBUTTONDOWN));
        break;
      case SDL_CONTROLLERDEVICEADDED:
        if (use_controllers_ && controller_ == nullptr) open_first_controller(now_s, out);
        break;
      case SDL_CONTROLLERDEVICEREMOVED:
        if (controller_ != nullptr && ev.cdevice.which == controller_id_) {
          SDL_GameControllerClose(controller_);
          controller_ = nullptr;
          controller_id_ = -1;
          out.push_back(source_event(now_s, EventKind::kDisconnected, Source::kController));
          open_first_controller(now_s, out);  // another one may be plugged in
        }
        break;
      case SDL_CONTROLLERSENSORUPDATE:
        if (controller_ != nullptr && ev.csensor.which == controller_id_) {
          const float* d = ev.csensor.data;
          const auto kind = ev.csensor.sensor == SDL_SENSOR_ACCEL ? EventKind::kPadAccel : EventKind::kPadGyro;
          if (ev.csensor.sensor == SDL_SENSOR_ACCEL || ev.csensor.sensor == SDL_SENSOR_GYRO) {
            // Sensor timestamps (µs) keep sample spacing exact when the hardware provides them.
            double t = now_s;
            if (ev.csensor.timestamp_us != 0) {
              const double ts = 1e-6 * static_cast<double>(ev.csensor.timestamp_us);
              if (!have_sensor_base_) {
                sensor_base_s_ = ts;
                input_base_s_ = now_s;
                have_sensor_base_ = true;
              }
              t = std::min(now_s, input_base_s_ + (ts - sensor_base_s_));
            }
            out.push_back(vector_event(t, kind, d[0], d[1], d[2]));
          }
        }
        break;
      case SDL_CONTROLLERAXISMOTION:
        // The left stick (or a Wii Remote's Nunchuk through SDL's HIDAPI driver) steers the spatula.
        if (controller_ != nullptr && ev.caxis.which == controller_id_ &&
            (ev.caxis.axis == SDL_CONTROLLER_AXIS_LEFTX || ev.caxis.axis == SDL_CONTROLLER_AXIS_LEFTY)) {
          const double x = SDL_GameControllerGetAxis(controller_, SDL_CONTROLLER_AXIS_LEFTX);
          const double y = SDL_GameControllerGetAxis(controller_, SDL_CONTROLLER_AXIS_LEFTY);
          out.push_back(vector_event(now_s, EventKind::kStick, 100.0 * x / 32767.0, -100.0 * y / 32767.0, 0.0));
        }
        break;
      case SDL_CONTROLLERBUTTONDOWN:
      case SDL_CONTROLLERBUTTONUP:
        if (controller_ != nullptr && ev.cbutton.which == controller_id_) {
          if (const auto b = button_for_pad(ev.cbutton.button)) out.push_back(button_event(now_s, *b, ev.type == SDL_CONTROLLERBUTTONDOWN));
        }
        break;
      default:
        break;
    }
  }
}

}  // namespace np::input
