#pragma once
/// \file motion.hpp
/// The visitor's motion and the clip set (issue 17): what the recogniser reads from the pan's
/// motion and the spatula over a sliding window, the clips of a set with the motion each shows,
/// and the state of choosing and switching between them. Part of the pure player model
/// (included by food_model.hpp): no I/O, no clock, fixed-size buffers.
///
/// Pan frame as in SPEC B: +x right, +y away from the visitor, +z up. The descriptor mirrors
/// atlas/set_manifest.hpp's MotionDescriptor (the model links Eigen only, so it has its own
/// copy of the few enums; player/app converts).

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

namespace np::food {

/// What the visitor does (set.json `motion.kind`).
enum class MotionKind : std::int32_t { kRest = 0, kSwing, kCircle, kJerk };
/// The axis a swing or jerk runs along: x = left-right, y = forward-back.
enum class MotionAxis : std::int32_t { kNone = 0, kX, kY };
/// Which way a circle turns seen from above.
enum class MotionSense : std::int32_t { kNone = 0, kCcw, kCw };

/// A motion: a clip's descriptor, or what the recogniser saw.
struct Motion {
  MotionKind kind = MotionKind::kRest;
  MotionAxis axis = MotionAxis::kNone;     ///< swing, jerk; else kNone
  MotionSense sense = MotionSense::kNone;  ///< circle; else kNone
  double frequency_hz = 0.0;               ///< swing, circle: cycles per second; else 0
  double amplitude_m = 0.0;                ///< swing, circle: peak displacement (pan, or spatula radius), m
};

/// "rest", "swing", ... (logs and tests).
const char* motion_kind_name(MotionKind k);

/// Thresholds of the recogniser (docs/player-model.md, "Recognising the motion", lists each).
struct RecognitionConfig {
  double window_s = 1.2;               ///< sliding window the features are taken over, s, (0, 4]
  double rest_accel_m_s2 = 1.0;        ///< pan acceleration RMS (x and y together) below this: no swing or circle, m/s^2
  double circle_ratio = 0.35;          ///< minor/major principal variance of the acceleration at or above this: a circle
  double loud_accel_m_s2 = 3.0;        ///< |a_xy| above this is "loud" (burst segmentation), m/s^2
  double quiet_s = 0.25;               ///< a quiet stretch at least this long separates two loud segments, s
  double burst_max_s = 0.5;            ///< a loud segment at most this long, quiet on both sides, is a jerk, s
  double jerk_crest = 2.2;             ///< ... and its peak |a_xy| is this many window RMS |a_xy| (crest factor)
  double jerk_hold_s = 2.5;            ///< a jerk stays recognised this long after its burst unless sustained motion follows, s
  double spatula_min_turns = 0.25;     ///< net turns of the spatula about the pan axis in the window for a circle
  double spatula_active_share = 0.6;   ///< share of the window the spatula must be in the food
  double spatula_min_radius_m = 0.03;  ///< the spatula's angle counts only this far from the axis, m
};

/// Choosing and switching clips (docs/player-model.md, "Choosing and switching").
struct SwitchConfig {
  double dwell_s = 0.3;       ///< a new best clip must win this long before the switch starts, s, >= 0
  double min_play_s = 1.0;    ///< a clip plays at least this long before another may follow, s, >= 0
  double reach_s = 0.5;       ///< how far ahead the cursor's path is searched for a set transition, s, >= 0
  double fade_s = 0.4;        ///< cross-fade length when no transition is within reach, s, > 0
  double max_cost = 2.0;      ///< set transitions dearer than this (noodle diameters) are never taken, >= 0
};

/// One clip of the set as the model needs it: the loop the clock plays (compiled from its atlas)
/// and the motion it shows.
struct ClipLoop {
  int frame_count = 0;
  double fps = 28.0;
  std::vector<Eigen::Vector2d> centroid_m;  ///< [frame_count] or empty (SPEC C3, per clip)
  std::vector<int> transition_offsets;      ///< [frame_count + 1] CSR of in-clip transitions (C4)
  std::vector<int> transition_targets;
  Motion motion;
  std::vector<int> cross_offsets;           ///< [frame_count + 1] CSR of set transitions leaving each frame
};

/// A set transition as compiled: from a frame of one clip (its CSR row) to another clip's frame.
struct CrossTransition {
  int to_clip = 0;
  int to_frame = 0;
  double cost = 0.0;  ///< noodle-state distance, noodle diameters (set.json)
};

/// Capacity of the recogniser's ring buffer: 1.2 s at up to 200 frames per second. At higher
/// frame rates the window shortens to what the ring holds.
inline constexpr int kMotionSamples = 256;

/// One frame's input as the recogniser keeps it.
struct MotionSample {
  double dt_s = 0.0;
  Eigen::Vector2d accel_m_s2{0.0, 0.0};   ///< the pan's horizontal acceleration, world x/y, gravity excluded
  Eigen::Vector2d spatula_m{0.0, 0.0};    ///< spatula position, pan frame (valid when `spatula`)
  bool spatula = false;                   ///< the spatula was in the food
};

/// The recogniser's state: the ring of recent samples and the jerk hold.
struct RecognizerState {
  std::array<MotionSample, kMotionSamples> ring{};
  int head = 0;                 ///< index the next sample goes to
  int count = 0;                ///< samples held, <= kMotionSamples
  double jerk_left_s = 0.0;     ///< time the last burst keeps "jerk" recognised
  Motion motion;                ///< last recognised motion
};

/// A switch between clips, for the switch log.
struct SwitchEvent {
  double time_s = 0.0;
  int from_clip = 0;
  int to_clip = 0;
  int from_frame = 0;
  int to_frame = 0;
  double cost = -1.0;  ///< the set transition's cost, or < 0 for a cross-fade
};

/// Which clip plays and how the next one is reached.
struct ClipState {
  int clip = 0;                 ///< the clip the clock plays
  double playing_s = 0.0;       ///< time since the last switch
  int candidate = 0;            ///< the best-matching clip, and how long it has been best
  double candidate_s = 0.0;
  int target = -1;              ///< clip a switch is under way to, -1 = none
  int plan_from = -1;           ///< frame of `clip` whose set transition will be taken, -1 = none
  int plan_to = 0;
  double plan_cost = 0.0;
  double plan_left_s = 0.0;     ///< time left to reach `plan_from` before falling back to a fade
  int fade_clip = -1;           ///< the clip fading out, -1 = none
  double fade_cursor = 0.0;     ///< its frame position, and direction
  int fade_direction = 1;
  double fade_left_s = 0.0;     ///< time left of the cross-fade
  int switches = 0;             ///< switches so far
  SwitchEvent last;             ///< the most recent switch
};

}  // namespace np::food
