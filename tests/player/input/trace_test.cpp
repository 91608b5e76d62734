#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "atlas/diagnostics.hpp"
#include "player/input/replay_source.hpp"
#include "player/input/trace.hpp"
#include "tests/support/temp_dir.hpp"

using namespace np::input;

namespace {

std::string error_of(const std::string& text) {
  try {
    parse_trace(text, "t.trace");
  } catch (const np::UserError& e) {
    CHECK(e.code() == np::ExitCode::kBadInput);
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("a trace round-trips through text exactly", "[input][trace]") {
  Trace t;
  t.dt_s = 1.0 / 60.0;
  t.events.push_back(vector_event(0.1, EventKind::kWiiAccel, -50, 0.0, 86.6025403784));
  t.events.push_back(vector_event(0.1 + 1e-9, EventKind::kPadGyro, 0.1, -0.2, 1.0 / 3.0));
  t.events.push_back(button_event(0.25, Button::kTiltLeft, true));
  t.events.push_back(vector_event(0.3, EventKind::kPointer, 0.25, -0.5, 0.7853981633974483));
  InputEvent d;
  d.t_s = 0.4;
  d.kind = EventKind::kDisconnected;
  d.code = static_cast<int>(Source::kWiimote);
  t.events.push_back(d);
  const Trace back = parse_trace(format_trace(t), "x.trace");
  REQUIRE(back.events.size() == t.events.size());
  CHECK(back.dt_s == t.dt_s);
  for (std::size_t i = 0; i < t.events.size(); ++i) {
    CHECK(back.events[i].t_s == t.events[i].t_s);
    CHECK(back.events[i].kind == t.events[i].kind);
    CHECK(back.events[i].v == t.events[i].v);
    CHECK(back.events[i].code == t.events[i].code);
    CHECK(back.events[i].down == t.events[i].down);
  }
}

TEST_CASE("trace errors name file:line:column and the fix", "[input][trace]") {
  CHECK(error_of("hello\n").rfind("t.trace:1:1: error:", 0) == 0);
  const std::string bad_kind = error_of("noodlepan-trace 1\ndt_s 0.01\n0.5 wii_acel 0 0 100\n");
  CHECK(bad_kind.rfind("t.trace:3:5: error:", 0) == 0);
  CHECK(bad_kind.find("wii_acel") != std::string::npos);
  CHECK(bad_kind.find("fix:") != std::string::npos);
  CHECK(error_of("noodlepan-trace 1\n0.5 button tilt_left sideways\n").rfind("t.trace:2:22:", 0) == 0);
  CHECK(error_of("noodlepan-trace 1\n0.5 button shake down\n0.4 button shake up\n").rfind("t.trace:3:1:", 0) == 0);
  CHECK(error_of("noodlepan-trace 1\n0.5 wii_accel 0 x 100\n").rfind("t.trace:2:17:", 0) == 0);
  CHECK(error_of("noodlepan-trace 1\ndt_s 0\n").rfind("t.trace:2:6:", 0) == 0);
  CHECK(error_of("").rfind("t.trace:1:1:", 0) == 0);
}

TEST_CASE("replay delivers each event once - at the first frame whose time reaches it", "[input][trace]") {
  Trace t = parse_trace("noodlepan-trace 1\ndt_s 0.1\n0.05 button shake down\n0.1 button shake up\n0.25 button reset down\n", "r");
  ReplaySource r(t);
  std::vector<InputEvent> out;
  r.poll(0.1, out);
  CHECK(out.size() == 2);
  r.poll(0.2, out);
  CHECK(out.size() == 2);
  CHECK_FALSE(r.finished());
  r.poll(0.3, out);
  CHECK(out.size() == 3);
  CHECK(r.finished());

  ReplaySource loop(t, true);  // a pass lasts duration + dt = 0.35 s
  out.clear();
  loop.poll(1.0, out);
  CHECK(out.size() == 9);  // three whole passes, starting at 0, 0.35 and 0.7
  CHECK(out.back().t_s == Approx(0.95));
  CHECK_FALSE(loop.finished());
}

TEST_CASE("a recorded trace appears only when committed", "[input][trace]") {
  np::test::TempDir dir("trace");
  const auto path = dir / "rec.trace";
  {
    TraceWriter w(path, 0.02);
    w.write(button_event(0.5, Button::kSpatula, true));
    CHECK_FALSE(std::filesystem::exists(path));
  }
  CHECK_FALSE(std::filesystem::exists(path));  // abandoned: nothing left behind
  {
    TraceWriter w(path, 0.02);
    w.write(button_event(0.5, Button::kSpatula, true));
    w.commit();
  }
  const Trace t = read_trace(path);
  CHECK(t.dt_s == 0.02);
  REQUIRE(t.events.size() == 1);
  CHECK(t.events[0].code == static_cast<int>(Button::kSpatula));
  CHECK(std::distance(std::filesystem::directory_iterator(dir.path()), std::filesystem::directory_iterator()) == 1);
}

TEST_CASE("the shipped traces parse", "[input][trace]") {
  for (const char* name : {"tilt_left", "tilt_right", "shake", "stir", "idle"}) {
    const auto path = np::test::source_dir() / "data" / "traces" / (std::string(name) + ".trace");
    INFO(path);
    const Trace t = read_trace(path);
    CHECK(t.duration_s() > 1.0);
  }
}

TEST_CASE("a trace file is bounded and its error lines stay short", "[input][trace][bounds]") {
  np::test::TempDir dir("trace-bounds");
  std::filesystem::create_symlink("/dev/zero", dir / "zero.trace");
  try {
    read_trace(dir / "zero.trace");
    FAIL("a device was read as a trace");
  } catch (const np::UserError& e) {
    CHECK(e.code() == np::ExitCode::kBadInput);
    CHECK(std::string(e.what()).find("not a regular file") != std::string::npos);
  }
  { std::ofstream(dir / "big.trace") << "noodlepan-trace 1\n"; }
  std::filesystem::resize_file(dir / "big.trace", kMaxTraceBytes + 1);
  CHECK_THROWS_WITH(read_trace(dir / "big.trace"), Catch::Contains("larger than"));
  const std::string huge(1 << 20, '9');
  const std::string line = error_of("noodlepan-trace 1\n0.5 wii_accel 0 x" + huge + " 100\n");
  CHECK(line.size() < 300);
  CHECK(error_of("noodlepan-trace 1\n0.5 " + huge + "\n").size() < 300);
}

TEST_CASE("a trace cannot ask for an endless or overflowing replay", "[input][trace][bounds]") {
  // Before: t = 1e9 s set about 6e10 frames; 1e300 or dt_s 1e-300 overflowed the frame count's
  // cast (undefined behaviour; the player wrote 0 frames and exited 0).
  const std::string late = error_of("noodlepan-trace 1\ndt_s 0.0166666666666666664\n0 button shake down\n1e9 button shake up\n");
  CHECK(late.rfind("t.trace:4:1: error:", 0) == 0);
  CHECK(late.find("10000000 frames") != std::string::npos);
  CHECK(error_of("noodlepan-trace 1\n1e300 button shake up\n").rfind("t.trace:2:1: error:", 0) == 0);
  CHECK(error_of("noodlepan-trace 1\ndt_s 1e-300\n1 button shake up\n").rfind("t.trace:2:6: error: dt_s must be", 0) == 0);
  CHECK(error_of("noodlepan-trace 1\n-1e300 button shake up\n").rfind("t.trace:2:1: error: timestamp is negative", 0) == 0);
  // Within the bound the frame count is exact: the last event's frame plus one.
  const Trace ok = parse_trace("noodlepan-trace 1\ndt_s 0.01\n0 button shake down\n2.5 button shake up\n", "ok.trace");
  CHECK(ok.replay_frames() == 251);
  const double last_s = 0.01 * static_cast<double>(kMaxReplayFrames);
  const Trace longest = parse_trace("noodlepan-trace 1\ndt_s 0.01\n" + std::to_string(last_s) + " button shake up\n", "l.trace");
  CHECK(longest.replay_frames() <= kMaxReplayFrames + 1);
}
