// The health line (issue 21): its fields, their order and format, and when it is due.
#include <catch2/catch.hpp>

#include <csignal>
#include <string>

#include "atlas/diagnostics.hpp"
#include "player/app/health.hpp"
#include "player/config/app_config.hpp"
#include "tests/support/temp_dir.hpp"

using np::app::format_health_line;
using np::app::HealthFigures;
using np::app::HealthLine;
using np::app::HealthSchedule;

TEST_CASE("the health line names every figure in a stable order", "[player][app][health]") {
  HealthFigures f;
  f.uptime_s = 3600.04;
  f.frames = 216000;
  f.fps_mean = 59.94;
  f.fps_p99 = 51.26;
  f.input = "wiimote";
  f.connected = true;
  f.resets = 3;
  f.attract_s = 1234.5;
  f.rss_kib = 81234;
  HealthLine line;
  const std::size_t n = format_health_line(f, line);
  const std::string s(line.data(), n);
  CHECK(s ==
        "player: health uptime_s=3600.0 frames=216000 fps_mean=59.9 fps_p99=51.3 input=wiimote connected=1 "
        "resets=3 attract_s=1234.5 rss_kib=81234\n");
  f.connected = false;
  f.input = "controller";
  format_health_line(f, line);
  CHECK(std::string(line.data()).find(" input=controller connected=0 ") != std::string::npos);
}

TEST_CASE("a health line with absurd figures still fits its buffer and ends the line", "[player][app][health]") {
  HealthFigures f;
  f.uptime_s = 1e300;
  f.attract_s = 1e300;
  HealthLine line;
  const std::size_t n = format_health_line(f, line);
  REQUIRE(n > 0);
  CHECK(n < line.size());
  CHECK(line[n - 1] == '\n');
  CHECK(line[n] == '\0');
}

TEST_CASE("this process's resident memory is read from /proc", "[player][app][health]") {
  const long kib = np::app::resident_kib();
  CHECK(kib > 100);  // a Catch2 binary is more than 100 KiB resident
  CHECK(kib < 16L * 1024 * 1024);
}

TEST_CASE("health lines are due once per interval, none when it is 0", "[player][app][health]") {
  HealthSchedule every_2s(2.0);
  int lines = 0;
  for (int frame = 1; frame <= 600; ++frame) lines += every_2s.due(frame / 60.0) ? 1 : 0;
  CHECK(lines == 5);  // at 2, 4, 6, 8 and 10 s of 10 s
  HealthSchedule after_stall(1.0);
  CHECK(after_stall.due(5.5));  // a stall of 5.5 s: one line, not five
  CHECK_FALSE(after_stall.due(5.9));
  CHECK(after_stall.due(6.0));
  HealthSchedule off(0.0);
  bool any = false;
  for (int frame = 1; frame <= 600; ++frame) any = any || off.due(frame / 60.0);
  CHECK_FALSE(any);
}

TEST_CASE("SIGUSR1 asks for one health line", "[player][app][health]") {
  np::app::install_health_signal();
  CHECK_FALSE(np::app::take_health_request());
  REQUIRE(std::raise(SIGUSR1) == 0);
  CHECK(np::app::take_health_request());
  CHECK_FALSE(np::app::take_health_request());
}

namespace {

np::config::AppConfig read_kiosk(const std::string& yaml_text, np::Diagnostics& diag) {
  const auto doc = np::yaml::load_string(yaml_text, "k.yaml", diag);
  REQUIRE(doc);
  return np::config::read_app_config(*doc, diag);
}

}  // namespace

TEST_CASE("kiosk.health_interval_s: default 60, 0 turns it off, a negative one is an error", "[app][config][health]") {
  np::Diagnostics diag;
  CHECK(read_kiosk("model: {}\n", diag).kiosk.health_interval_s == 60.0);
  CHECK(read_kiosk("kiosk: {health_interval_s: 0}\n", diag).kiosk.health_interval_s == 0.0);
  CHECK(read_kiosk("kiosk: {health_interval_s: 2.5}\n", diag).kiosk.health_interval_s == 2.5);
  CHECK(diag.empty());
  read_kiosk("kiosk:\n  health_interval_s: -1\n", diag);
  REQUIRE(diag.size() == 1);
  CHECK(format(diag.items().front()).find("k.yaml:2:") != std::string::npos);
  CHECK(format(diag.items().front()).find("health_interval_s") != std::string::npos);
  const auto shipped = np::config::load_app_config(np::test::source_dir() / "configs" / "kiosk.yaml");
  CHECK(shipped.kiosk.health_interval_s == 60.0);
}
