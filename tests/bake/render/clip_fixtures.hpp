#pragma once
/// \file clip_fixtures.hpp
/// Small clips built in memory for the renderer's tests: straight noodles, crossings, and a
/// synthetic stirred clip (no simulation needed).

#include <cmath>
#include <vector>

#include "bake/clip/clip.hpp"

namespace np::test {

/// A straight noodle from (x0, y, z) to (x1, y, z) sampled by `masses` masses.
struct Strand {
  double x0, y0, z0, x1, y1, z1;
  double diameter_m;
  int masses = 6;
};

/// A clip of `frames` identical frames of `strands`, in a pan of radius `pan_radius_m`. The
/// centroid dataset holds the true centre of gravity of all masses.
inline clip::Clip make_clip(const std::vector<Strand>& strands, double pan_radius_m = 0.1, int frames = 1,
                            double fps = 28.0) {
  clip::Clip c;
  c.generator = "test";
  c.pan_radius_m = pan_radius_m;
  c.wall_height_m = 0.05;
  c.fps = fps;
  c.strand_offsets.push_back(0);
  std::vector<float> frame;
  for (const Strand& s : strands) {
    for (int i = 0; i < s.masses; ++i) {
      const double t = s.masses > 1 ? static_cast<double>(i) / (s.masses - 1) : 0.0;
      frame.push_back(static_cast<float>(s.x0 + t * (s.x1 - s.x0)));
      frame.push_back(static_cast<float>(s.y0 + t * (s.y1 - s.y0)));
      frame.push_back(static_cast<float>(s.z0 + t * (s.z1 - s.z0)));
    }
    c.strand_offsets.push_back(c.strand_offsets.back() + s.masses);
    c.diameter_m.push_back(static_cast<float>(s.diameter_m));
  }
  const int p = c.strand_offsets.back();
  double cen[3] = {0, 0, 0};
  for (int i = 0; i < p; ++i) {
    for (int d = 0; d < 3; ++d) cen[d] += frame[static_cast<std::size_t>(3 * i + d)];
  }
  for (int f = 0; f < frames; ++f) {
    c.time_s.push_back(f / fps);
    c.positions.insert(c.positions.end(), frame.begin(), frame.end());
    for (double x : cen) c.centroid.push_back(static_cast<float>(x / p));
  }
  return c;
}

/// A synthetic "stirred" clip: `strands` wavy noodles of `masses` masses each, in a pan of radius
/// 0.1625 m, whose shapes drift along a closed path in state space with period `period` frames,
/// so frames k and k + period are identical and frames half a period apart differ.
inline clip::Clip make_stirred_clip(int strands, int masses, int frames, int period, double fps = 28.0) {
  clip::Clip c;
  c.generator = "synthetic";
  c.pan_radius_m = 0.1625;
  c.wall_height_m = 0.064;
  c.fps = fps;
  c.strand_offsets.push_back(0);
  const double d = 0.003;
  for (int s = 0; s < strands; ++s) {
    c.strand_offsets.push_back(c.strand_offsets.back() + masses);
    c.diameter_m.push_back(static_cast<float>(d));
  }
  const double two_pi = 6.283185307179586;
  for (int f = 0; f < frames; ++f) {
    const double phase = two_pi * f / period;
    c.time_s.push_back(f / fps);
    double cen[3] = {0, 0, 0};
    for (int s = 0; s < strands; ++s) {
      const double a0 = two_pi * s / strands + 0.6 * std::sin(phase + s);
      const double rad = 0.01 + 0.05 * std::fmod(0.37 * s, 1.0);
      const double cx = rad * std::cos(a0);
      const double cy = rad * std::sin(a0);
      const double dir = a0 + 1.3 + 0.8 * std::cos(phase * 2 + 0.5 * s);
      const double z = d * (0.5 + (s % 4));
      for (int i = 0; i < masses; ++i) {
        const double t = (static_cast<double>(i) / (masses - 1) - 0.5) * 0.2;  // 0.2 m long
        const double bend = 0.015 * std::sin(3.0 * t / 0.2 * two_pi / 3.0 + phase + s);
        const double x = cx + t * std::cos(dir) - bend * std::sin(dir);
        const double y = cy + t * std::sin(dir) + bend * std::cos(dir);
        const double zz = z + 0.5 * d * std::sin(5.0 * t / 0.2 + s);
        c.positions.push_back(static_cast<float>(x));
        c.positions.push_back(static_cast<float>(y));
        c.positions.push_back(static_cast<float>(std::max(zz, 0.5 * d)));
        cen[0] += x;
        cen[1] += y;
        cen[2] += std::max(zz, 0.5 * d);
      }
    }
    const int p = strands * masses;
    for (double x : cen) c.centroid.push_back(static_cast<float>(x / p));
  }
  return c;
}

}  // namespace np::test
