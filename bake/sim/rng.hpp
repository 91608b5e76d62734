#pragma once
/// \file rng.hpp
/// The simulation's own random numbers: xoshiro256** (Blackman & Vigna 2018) seeded through
/// splitmix64, and our own distributions. std:: distributions are implementation-defined and
/// would break "same seed, same clip" across standard libraries, so none are used.

#include <array>
#include <cstdint>

namespace np::sim {

/// xoshiro256** over an external state array (State::rng holds it, so checkpoints capture it).
class Rng {
 public:
  explicit Rng(std::array<std::uint64_t, 4>& state) : s_(state) {}

  /// Seeds `state` from one 64-bit seed with splitmix64 (never all-zero).
  static void seed(std::array<std::uint64_t, 4>& state, std::uint64_t seed);

  /// Next raw 64-bit output.
  std::uint64_t next();
  /// Uniform in [0, 1) with 53 random bits.
  double uniform();
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Standard normal (Box-Muller, one value per call; uses only sqrt/log/cos).
  double normal();

 private:
  std::array<std::uint64_t, 4>& s_;
};

}  // namespace np::sim
