#include <catch2/catch.hpp>

#include "player/input/input_mapper.hpp"
#include "player/input/trace.hpp"

using namespace np::input;

TEST_CASE("a full stick deflection moves the spatula at stick speed", "[stick]") {
  InputMapper m;
  const MapperSettings& s = m.settings();
  m.push(vector_event(0.0, EventKind::kStick, s.stick_full_counts, 0.0, 0.0));
  const FrameInput f = m.end_frame(0.25, 0.25);
  CHECK(f.activity);
  CHECK(f.spatula.position_m.x() == Approx(s.stick_speed_m_s * 0.25));
  CHECK(f.spatula.position_m.y() == Approx(0.0).margin(1e-12));
  // The stick holds its deflection until the next sample: the spatula keeps moving.
  const FrameInput g = m.end_frame(0.5, 0.25);
  CHECK(g.spatula.position_m.x() == Approx(s.stick_speed_m_s * 0.5));
}

TEST_CASE("a resting stick stick inside the dead zone leaves the spatula still", "[stick]") {
  InputMapper m;
  const MapperSettings& s = m.settings();
  m.push(vector_event(0.0, EventKind::kStick, 0.5 * s.stick_deadzone * s.stick_full_counts, 0.0, 0.0));
  const FrameInput f = m.end_frame(1.0, 1.0);
  CHECK_FALSE(f.activity);
  CHECK(f.spatula.position_m.norm() == 0.0);
  CHECK_FALSE(is_user_activity(vector_event(0.0, EventKind::kStick, 3.0, -2.0, 0.0), s));
}

TEST_CASE("the stick cannot steer the spatula out of the pan", "[stick]") {
  InputMapper m;
  const MapperSettings& s = m.settings();
  m.push(vector_event(0.0, EventKind::kStick, 0.0, -3.0 * s.stick_full_counts, 0.0));
  const FrameInput f = m.end_frame(10.0, 10.0);
  CHECK(f.spatula.position_m.head<2>().norm() == Approx(s.pan_radius_m));
  CHECK(f.spatula.position_m.y() < 0.0);
}

TEST_CASE("stick stick samples round-trip through a trace", "[stick][trace]") {
  Trace t;
  t.dt_s = 1.0 / 60.0;
  t.events.push_back(vector_event(0.25, EventKind::kStick, 87.0, -12.0, 0.0));
  const Trace back = parse_trace(format_trace(t), "n.trace");
  REQUIRE(back.events.size() == 1);
  CHECK(back.events[0].kind == EventKind::kStick);
  CHECK(back.events[0].v[0] == 87.0);
  CHECK(back.events[0].v[1] == -12.0);
}
