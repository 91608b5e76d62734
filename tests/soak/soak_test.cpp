// The soak's checks over a short run, and each check shown to catch the fault it is for.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "tests/soak/soak_run.hpp"

using namespace np;

namespace {

soak::SoakOptions short_soak(long frames, std::uint64_t seed) {
  soak::SoakOptions o;
  o.frames = frames;
  o.warmup_frames = frames / 4;
  o.rss_every = 1000;
  o.visitor.seed = seed;
  return o;
}

}  // namespace

TEST_CASE("20000 frames of random play keep the volume - finite numbers - the pan handed back", "[soak]") {
  const soak::SoakOptions o = short_soak(20'000, 3);
  const soak::SoakReport r = soak::run_soak(o);
  INFO(soak::failures(r, o));
  CHECK(soak::failures(r, o).empty());
  CHECK(r.frames == 20'000);
  CHECK(r.max_volume_error <= 1e-9);
  CHECK(r.non_finite == 0);
  CHECK(r.step_allocations == 0);
  CHECK(r.handback_errors == 0);
  // The run exercised what the checks guard: resets, a controller leaving and returning.
  CHECK(r.visitor.resets >= 2);
  CHECK(r.visitor.unplugs >= 2);
  CHECK(r.visitor.replugs >= 2);
  CHECK(r.rss_start_kib > 0);
}

TEST_CASE("the soak is deterministic: the same seed ends in the same state, another seed elsewhere", "[soak]") {
  const soak::SoakReport a = soak::run_soak(short_soak(3000, 11));
  const soak::SoakReport b = soak::run_soak(short_soak(3000, 11));
  const soak::SoakReport c = soak::run_soak(short_soak(3000, 12));
  CHECK(a.state_hash == b.state_hash);
  CHECK(a.state_hash != c.state_hash);
}

TEST_CASE("the soak's volume and finiteness checks see a planted leak and a planted NaN", "[soak]") {
  const food::Model model = food::compile_model(food::ModelConfig{});
  food::State s = food::initial_state(model);
  const double v0 = food::volume(model, s);
  CHECK(soak::volume_error(model, s, v0) < 1e-15);
  s.height_m[3] += 1e-9 * v0 / model.area_m2[3] * 2.0;  // 2e-9 of the volume appears from nowhere
  CHECK(soak::volume_error(model, s, v0) > 1e-9);
  CHECK(soak::count_non_finite(s) == 0);
  s.tex_offset_m[5].x() = std::numeric_limits<double>::quiet_NaN();
  s.height_m[7] = std::numeric_limits<double>::infinity();
  CHECK(soak::count_non_finite(s) == 2);
}

TEST_CASE("a soak report fails on each broken figure", "[soak]") {
  const soak::SoakOptions o;
  soak::SoakReport r;
  r.rss_start_kib = 10'000;
  r.rss_end_kib = 10'000;
  CHECK(soak::failures(r, o).empty());
  soak::SoakReport volume = r;
  volume.max_volume_error = 2e-9;
  CHECK(soak::failures(volume, o).find("volume") != std::string::npos);
  soak::SoakReport memory = r;
  memory.rss_end_kib = r.rss_start_kib + o.rss_drift_limit_kib + 1;
  CHECK(soak::failures(memory, o).find("memory") != std::string::npos);
  soak::SoakReport handback = r;
  handback.handback_errors = 1;
  CHECK(soak::failures(handback, o).find("hand-back") != std::string::npos);
  soak::SoakReport alloc = r;
  alloc.step_allocations = 1;
  CHECK(soak::failures(alloc, o).find("allocation") != std::string::npos);
}

TEST_CASE("the soak's allocation counter counts operator new", "[soak]") {
  const long before = soak::heap_allocations();
  void* p = ::operator new(64);  // called directly: a new-expression the optimiser may elide
  ::operator delete(p);
  CHECK(soak::heap_allocations() - before == 1);
  CHECK(soak::resident_kib() > 0);
}
