#pragma once
/// \file replay_source.hpp
/// Plays a trace back: `poll(now_s)` returns the events with t_s <= now_s. The app advances
/// `now_s` by the trace's fixed dt each frame, never by wall time, so a replay is deterministic.

#include "player/input/input_source.hpp"
#include "player/input/trace.hpp"

namespace np::input {

class ReplaySource final : public InputSource {
 public:
  /// `loop`: after the last event, start over (attract mode); time keeps running forward and the
  /// trace's timestamps are offset by whole passes.
  explicit ReplaySource(Trace trace, bool loop = false);

  void poll(double now_s, std::vector<InputEvent>& out) override;
  bool connected() const override { return true; }
  std::string name() const override;

  /// True once every event has been delivered (never for a looping replay).
  bool finished() const;
  /// Starts from the first event again, at input time `now_s`.
  void restart(double now_s);
  const Trace& trace() const { return trace_; }

 private:
  Trace trace_;
  bool loop_;
  std::size_t next_ = 0;
  double offset_s_ = 0.0;  ///< added to every timestamp (loop passes, restarts)
};

}  // namespace np::input
