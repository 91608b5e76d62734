#pragma once
/// \file soak_run.hpp
/// The player's model and input path soaked: a RandomVisitor's events through the player's own
/// FrameDriver (mapping + model step) for many frames, no display. Every frame checks the food's
/// volume (heightfield + spilled) against the initial volume (re-taken at each reset), that no
/// number in the pan and food state is NaN or infinite, that no height is negative, that the step
/// allocates nothing, and that the pan is handed back when the controller vanishes and taken
/// again when it returns; resident memory is sampled every `rss_every` frames.

#include <cstdint>
#include <functional>

#include "player/app/frame_driver.hpp"
#include "tests/soak/random_visitor.hpp"

namespace np::soak {

struct SoakOptions {
  long frames = 1'000'000;
  double dt_s = 1.0 / 60.0;
  food::ModelConfig model;       ///< the model's constants (defaults: the thesis's 317-cell pan)
  input::MapperSettings mapper;  ///< the input mapping's (kiosk.yaml `input:`)
  VisitorSettings visitor;
  long rss_every = 10'000;          ///< frames between resident-memory samples
  long warmup_frames = 10'000;      ///< RSS drift is measured from the first sample after these
  double volume_tolerance = 1e-9;   ///< relative
  long rss_drift_limit_kib = 1024;  ///< a larger growth after warm-up fails the soak
};

/// The figures the soak prints (one CSV row) and judges.
struct SoakReport {
  long frames = 0;
  double max_volume_error = 0.0;  ///< max |V + V_spilled - V_0| / V_0 over every frame
  long worst_volume_frame = -1;
  long non_finite = 0;  ///< NaN or inf numbers seen, summed over frames
  long first_non_finite_frame = -1;
  long negative_heights = 0;
  long step_allocations = 0;  ///< heap allocations inside frames without a reset
  long handback_errors = 0;   ///< frames where the pan did not follow who should drive it
  long first_handback_frame = -1;
  long stuck_spatula = 0;  ///< frames with the spatula down that nobody holds
  long rss_start_kib = 0;  ///< first sample after warm-up
  long rss_end_kib = 0;
  long rss_max_kib = 0;
  double frame_p50_us = 0.0;  ///< mapping + model step per frame
  double frame_p99_us = 0.0;
  VisitorCounts visitor;
  std::uint64_t state_hash = 0;  ///< of the final state, to compare runs
  long rss_drift_kib() const { return rss_end_kib - rss_start_kib; }
};

/// Called once per frame after the checks (tests plant faults through it); may be empty.
using FrameHook = std::function<void(long frame, app::FrameDriver& driver)>;

/// Runs the soak.
SoakReport run_soak(const SoakOptions& options, const FrameHook& hook = {});
/// The checks that failed, one line each ("" when all passed).
std::string failures(const SoakReport& report, const SoakOptions& options);

/// Relative volume error |V + V_spilled - reference| / reference of `state`.
double volume_error(const food::Model& model, const food::State& state, double reference_m3);
/// NaN or infinite numbers in the food state (heights, texture offsets, particles, G_c, clock,
/// spatula pose).
long count_non_finite(const food::State& state);
/// NaN or infinite numbers in one frame's mapped input (pan pose and motion, spatula).
long count_non_finite(const input::FrameInput& in);
/// Resident set size of this process, KiB (/proc/self/statm), or -1 where it cannot be read.
long resident_kib();
/// Heap allocations made by this process so far (counted by the soak's operator new).
long heap_allocations();

}  // namespace np::soak
