#include <catch2/catch.hpp>

#include "bake/sim/rng.hpp"

using np::sim::Rng;

TEST_CASE("own RNG: reproducible, uniform from 0 up to 1, normal with mean 0 and variance 1", "[rng]") {
  std::array<std::uint64_t, 4> a{}, b{};
  Rng::seed(a, 42);
  Rng::seed(b, 42);
  Rng ra(a), rb(b);
  for (int i = 0; i < 100; ++i) REQUIRE(ra.next() == rb.next());
  double sum = 0, sum2 = 0, lo = 1, hi = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double u = ra.uniform();
    lo = std::min(lo, u);
    hi = std::max(hi, u);
    const double z = rb.normal();
    sum += z;
    sum2 += z * z;
  }
  CHECK(lo >= 0.0);
  CHECK(hi < 1.0);
  CHECK(sum / n == Approx(0.0).margin(0.01));
  CHECK(sum2 / n == Approx(1.0).margin(0.02));
}

TEST_CASE("xoshiro256** matches its reference output", "[rng]") {
  // State {1, 2, 3, 4}: the reference implementation's first outputs.
  std::array<std::uint64_t, 4> s{1, 2, 3, 4};
  Rng r(s);
  CHECK(r.next() == 11520ULL);
  CHECK(r.next() == 0ULL);
  CHECK(r.next() == 1509978240ULL);
  CHECK(r.next() == 1215971899390074240ULL);
}
