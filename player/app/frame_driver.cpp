#include "player/app/frame_driver.hpp"

namespace np::app {

food::PanMotion to_pan_motion(const input::FrameInput& in, double dt_s) {
  food::PanMotion m;
  m.dt_s = dt_s;
  m.orientation = in.motion.orientation;
  m.accel_m_s2 = in.motion.accel_m_s2;
  m.angular_velocity_rad_s = in.motion.angular_velocity_rad_s;
  return m;
}

food::SpatulaInput to_spatula(const input::FrameInput& in) {
  food::SpatulaInput s;
  s.active = in.spatula.active;
  s.position_m = in.spatula.position_m;
  s.yaw_rad = in.spatula.yaw_rad;
  return s;
}

FrameDriver::FrameDriver(const food::Model& model, const input::MapperSettings& settings)
    : model_(model),
      mapper_(settings),
      state_(food::initial_state(model)),
      scratch_(food::make_scratch(model)) {}

const input::FrameInput& FrameDriver::advance(std::span<const input::InputEvent> events, double now_s, double dt_s) {
  for (const input::InputEvent& e : events) mapper_.push(e);
  input_ = mapper_.end_frame(now_s, dt_s);
  if (input_.reset) {
    state_ = food::initial_state(model_);
    ++resets_;
  }
  spatula_ = to_spatula(input_);
  food::step(model_, state_, scratch_, stats_, to_pan_motion(input_, dt_s), spatula_);
  return input_;
}

void FrameDriver::reset() {
  mapper_.reset();
  state_ = food::initial_state(model_);
}

}  // namespace np::app
