#pragma once
/// \file frame_driver.hpp
/// One frame of the player without the window: a frame's input events through the pure
/// mapping into the model's step (SPEC B + C2-C4). `run_player`, the tests and the frame
/// benchmark all drive the model through this, so what they measure is what the kiosk runs.

#include <span>

#include "player/input/input_mapper.hpp"
#include "player/model/food_model.hpp"

namespace np::app {

/// The mapped input as the model's types.
food::PanMotion to_pan_motion(const input::FrameInput& in, double dt_s);
food::SpatulaInput to_spatula(const input::FrameInput& in);

class FrameDriver {
 public:
  FrameDriver(const food::Model& model, const input::MapperSettings& settings);

  /// Feeds `events` (in timestamp order) to the mapping, closes the frame at input time `now_s`
  /// and steps the model by `dt_s`. The reset control restores the initial food.
  /// Returns the mapped input of this frame.
  const input::FrameInput& advance(std::span<const input::InputEvent> events, double now_s, double dt_s);
  /// Restores the initial food and levels the pan (a new visitor, the reset control).
  void reset();

  const food::Model& model() const { return model_; }
  const food::State& state() const { return state_; }
  const food::Stats& stats() const { return stats_; }
  const input::FrameInput& input() const { return input_; }
  const food::SpatulaInput& spatula() const { return spatula_; }
  input::InputMapper& mapper() { return mapper_; }
  /// Presses of the reset control so far (the health line's `resets`).
  long resets() const { return resets_; }

 private:
  const food::Model& model_;
  input::InputMapper mapper_;
  food::State state_;
  food::Scratch scratch_;
  food::Stats stats_;
  input::FrameInput input_;
  food::SpatulaInput spatula_;
  long resets_ = 0;
};

}  // namespace np::app
