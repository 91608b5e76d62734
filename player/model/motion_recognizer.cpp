/// \file motion_recognizer.cpp
/// The visitor's motion from the last `window_s` of input (issue 17): rest, a swing along x or y
/// (frequency, amplitude), a circle of the pan or of the spatula about the pan's axis (sense,
/// frequency, radius), or a jerk (a short loud burst with quiet on both sides: a high crest
/// factor). Every frame adds one sample to a fixed ring and re-reads the window, so the result is
/// a pure function of the recent input: deterministic, allocation-free, O(window).
/// docs/player-model.md ("Recognising the motion") lists the features and thresholds with units.

#include <algorithm>
#include <cmath>
#include <numbers>

#include "player/model/stages.hpp"

namespace np::food {
namespace {

constexpr int kRing = kMotionSamples;

/// The newest samples covering `window_s`: ring index of the oldest, count and time span.
struct Window {
  int first = 0;
  int n = 0;
  double span_s = 0.0;
};

Window window_of(const RecognizerState& rs, double window_s) {
  Window w;
  while (w.n < rs.count && w.span_s < window_s) {
    w.span_s += rs.ring[static_cast<std::size_t>((rs.head - 1 - w.n + 2 * kRing) % kRing)].dt_s;
    ++w.n;
  }
  w.first = (rs.head - w.n + kRing) % kRing;
  return w;
}

const MotionSample& at(const RecognizerState& rs, const Window& w, int i) {
  return rs.ring[static_cast<std::size_t>((w.first + i) % kRing)];
}

/// Principal axes of the horizontal acceleration over the window.
struct PanFeatures {
  Eigen::Vector2d mean{0.0, 0.0};
  double major = 0.0;                 ///< larger principal variance, (m/s^2)^2
  double minor = 0.0;                 ///< smaller one
  Eigen::Vector2d axis{1.0, 0.0};     ///< unit direction of the major axis
  double rms() const { return std::sqrt(major + minor); }
};

PanFeatures pan_features(const RecognizerState& rs, const Window& w) {
  PanFeatures p;
  for (int i = 0; i < w.n; ++i) p.mean += at(rs, w, i).accel_m_s2;
  p.mean /= std::max(1, w.n);
  double sxx = 0.0, syy = 0.0, sxy = 0.0;
  for (int i = 0; i < w.n; ++i) {
    const Eigen::Vector2d d = at(rs, w, i).accel_m_s2 - p.mean;
    sxx += d.x() * d.x();
    syy += d.y() * d.y();
    sxy += d.x() * d.y();
  }
  const double k = 1.0 / std::max(1, w.n);
  sxx *= k, syy *= k, sxy *= k;
  // Closed-form eigenvalues of the symmetric 2 x 2 covariance.
  const double half_tr = 0.5 * (sxx + syy);
  const double r = std::sqrt(0.25 * (sxx - syy) * (sxx - syy) + sxy * sxy);
  p.major = half_tr + r;
  p.minor = std::max(0.0, half_tr - r);
  const double angle = 0.5 * std::atan2(2.0 * sxy, sxx - syy);
  p.axis = Eigen::Vector2d(std::cos(angle), std::sin(angle));
  return p;
}

/// Loud segments of |a| (dips shorter than quiet_s merged): the longest, and the newest burst.
struct Bursts {
  double longest_s = 0.0;
  bool burst = false;          ///< a loud segment <= burst_max_s with quiet_s of quiet on both sides
  double burst_age_s = 0.0;    ///< time since that burst ended
  double burst_len_s = 0.0;
  double burst_peak_m_s2 = 0.0;
};

Bursts find_bursts(const RecognitionConfig& cfg, const RecognizerState& rs, const Window& w) {
  double sum_a2 = 0.0;  // the crest factor's denominator: RMS |a| over the whole window
  for (int i = 0; i < w.n; ++i) sum_a2 += at(rs, w, i).accel_m_s2.squaredNorm();
  const double rms = std::sqrt(sum_a2 / std::max(1, w.n));
  Bursts b;
  bool in_seg = false, quiet_before = false;
  double t = 0.0, seg_start = 0.0, last_loud = 0.0, peak = 0.0;
  const auto close = [&](bool quiet_after) {
    const double len = last_loud - seg_start;
    b.longest_s = std::max(b.longest_s, len);
    if (quiet_before && quiet_after && len <= cfg.burst_max_s && peak >= cfg.jerk_crest * rms) {
      b = Bursts{b.longest_s, true, w.span_s - last_loud, len, peak};
    }
  };
  for (int i = 0; i < w.n; ++i) {
    const MotionSample& s = at(rs, w, i);
    t += s.dt_s;
    const double a = s.accel_m_s2.norm();
    if (!(a > cfg.loud_accel_m_s2)) continue;
    const double begin = t - s.dt_s;
    if (!in_seg || begin - last_loud >= cfg.quiet_s) {
      if (in_seg) close(true);
      quiet_before = begin - (in_seg ? last_loud : 0.0) >= cfg.quiet_s;
      in_seg = true;
      seg_start = begin;
      peak = 0.0;
    }
    last_loud = t;
    peak = std::max(peak, a);
  }
  if (in_seg) close(w.span_s - last_loud >= cfg.quiet_s);
  return b;
}

/// Half-cycles of the acceleration along the major axis (zero crossings with a hysteresis of
/// 0.3 of its RMS, so noise does not count) -> cycles per second.
double swing_frequency(const RecognizerState& rs, const Window& w, const PanFeatures& p) {
  const double h = 0.3 * std::sqrt(p.major);
  int side = 0, crossings = 0;
  double t = 0.0, first = 0.0, last = 0.0;
  for (int i = 0; i < w.n; ++i) {
    const MotionSample& s = at(rs, w, i);
    t += s.dt_s;
    const double x = (s.accel_m_s2 - p.mean).dot(p.axis);
    const int now = x > h ? 1 : x < -h ? -1 : 0;
    if (now == 0 || now == side) continue;
    if (side != 0) {
      if (crossings == 0) first = t;
      last = t;
      ++crossings;
    }
    side = now;
  }
  if (crossings >= 2 && last > first) return 0.5 * (crossings - 1) / (last - first);
  return crossings > 0 && w.span_s > 0.0 ? 0.5 * crossings / w.span_s : 0.0;
}

/// Net angle (rad, counter-clockwise positive) the acceleration turned through over the window,
/// counting only steps where both samples are well away from zero.
double accel_turn_rad(const RecognizerState& rs, const Window& w, const PanFeatures& p) {
  const double floor = 0.3 * p.rms();
  double turn = 0.0;
  for (int i = 1; i < w.n; ++i) {
    const Eigen::Vector2d a = at(rs, w, i - 1).accel_m_s2 - p.mean;
    const Eigen::Vector2d b = at(rs, w, i).accel_m_s2 - p.mean;
    if (a.norm() < floor || b.norm() < floor) continue;
    turn += std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
  }
  return turn;
}

/// The spatula circling the pan's axis: in the food most of the window, at a steady distance
/// from the axis, turning through at least spatula_min_turns.
bool spatula_circle(const RecognitionConfig& cfg, const RecognizerState& rs, const Window& w, Motion& out) {
  double active_s = 0.0, turn = 0.0, r_sum = 0.0, r2_sum = 0.0;
  int n = 0;
  for (int i = 0; i < w.n; ++i) {
    const MotionSample& s = at(rs, w, i);
    if (!s.spatula) continue;
    active_s += s.dt_s;
    const double r = s.spatula_m.norm();
    r_sum += r, r2_sum += r * r, ++n;
    if (i == 0 || !at(rs, w, i - 1).spatula) continue;
    const Eigen::Vector2d a = at(rs, w, i - 1).spatula_m;
    const Eigen::Vector2d& b = s.spatula_m;
    if (a.norm() < cfg.spatula_min_radius_m || r < cfg.spatula_min_radius_m) continue;
    turn += std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
  }
  if (n < 2 || active_s < cfg.spatula_active_share * w.span_s) return false;
  const double mean_r = r_sum / n;
  const double sd_r = std::sqrt(std::max(0.0, r2_sum / n - mean_r * mean_r));
  const double turns = turn / (2.0 * std::numbers::pi);
  if (std::abs(turns) < cfg.spatula_min_turns || mean_r < cfg.spatula_min_radius_m || sd_r > 0.35 * mean_r) return false;
  out = Motion{MotionKind::kCircle, MotionAxis::kNone, turns > 0.0 ? MotionSense::kCcw : MotionSense::kCw,
               std::abs(turns) / active_s, mean_r};
  return true;
}

MotionAxis axis_of(const Eigen::Vector2d& dir) {
  return std::abs(dir.x()) >= std::abs(dir.y()) ? MotionAxis::kX : MotionAxis::kY;
}

/// A swing or circle of the pan itself, from the principal axes of its acceleration.
Motion pan_motion(const RecognitionConfig& cfg, const RecognizerState& rs, const Window& w, const PanFeatures& p) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi;
  if (p.major > 0.0 && p.minor >= cfg.circle_ratio * p.major) {
    const double turn = accel_turn_rad(rs, w, p);
    const double f = w.span_s > 0.0 ? std::abs(turn) / (kTwoPi * w.span_s) : 0.0;
    const double omega2 = (kTwoPi * f) * (kTwoPi * f);
    return Motion{MotionKind::kCircle, MotionAxis::kNone, turn >= 0.0 ? MotionSense::kCcw : MotionSense::kCw, f,
                  omega2 > 0.0 ? p.rms() / omega2 : 0.0};
  }
  const double f = swing_frequency(rs, w, p);
  const double omega2 = (kTwoPi * f) * (kTwoPi * f);
  // Peak acceleration of a sine is sqrt(2) x its RMS; displacement = acceleration / omega^2.
  return Motion{MotionKind::kSwing, axis_of(p.axis), MotionSense::kNone, f,
                omega2 > 0.0 ? std::sqrt(2.0 * p.major) / omega2 : 0.0};
}

}  // namespace

MotionSample motion_sample(const PanMotion& motion, const SpatulaInput& spatula) {
  MotionSample s;
  s.dt_s = std::isfinite(motion.dt_s) && motion.dt_s > 0.0 ? motion.dt_s : 0.0;
  if (motion.accel_m_s2.allFinite()) s.accel_m_s2 = motion.accel_m_s2.head<2>();
  s.spatula = spatula.active && spatula.position_m.allFinite();
  if (s.spatula) s.spatula_m = spatula.position_m.head<2>();
  return s;
}

Motion recognize_motion(const RecognitionConfig& cfg, RecognizerState& rs, const MotionSample& sample) {
  rs.ring[static_cast<std::size_t>(rs.head)] = sample;
  rs.head = (rs.head + 1) % kRing;
  rs.count = std::min(rs.count + 1, kRing);
  const Window w = window_of(rs, cfg.window_s);
  const PanFeatures p = pan_features(rs, w);
  const Bursts b = find_bursts(cfg, rs, w);
  rs.jerk_left_s = std::max(0.0, rs.jerk_left_s - sample.dt_s);
  if (b.burst) rs.jerk_left_s = std::max(rs.jerk_left_s, cfg.jerk_hold_s - b.burst_age_s);

  Motion m;
  if (spatula_circle(cfg, rs, w, m)) {
    // the spatula stirring in a circle
  } else if (rs.jerk_left_s > 0.0 && b.longest_s <= cfg.burst_max_s) {
    // Displacement of a one-cycle burst of length L and peak a: about a L^2 / (2 pi^2).
    const double len = b.burst ? b.burst_len_s : 0.0;
    const double amp = b.burst ? b.burst_peak_m_s2 * len * len / (2.0 * std::numbers::pi * std::numbers::pi)
                               : rs.motion.amplitude_m;
    const MotionAxis axis = rs.motion.kind == MotionKind::kJerk && !b.burst ? rs.motion.axis : axis_of(p.axis);
    m = Motion{MotionKind::kJerk, axis, MotionSense::kNone, 0.0, amp};
  } else if (p.rms() >= cfg.rest_accel_m_s2) {
    m = pan_motion(cfg, rs, w, p);
  }
  rs.motion = m;
  return m;
}

}  // namespace np::food
