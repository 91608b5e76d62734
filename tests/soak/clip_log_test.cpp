// The player's clip log over days of switching: memory stays flat, the latest switches listed.
#include <catch2/catch.hpp>

#include <sstream>

#include "player/app/clip_log.hpp"
#include "tests/soak/soak_run.hpp"

using namespace np;

TEST_CASE("a clip log of a week of switching allocates nothing past its ring - lists the latest", "[soak][app]") {
  app::ClipLog log({"rest", "swing_x"});
  food::Stats stats;
  stats.switched = true;
  const long switches = 3 * static_cast<long>(app::ClipLog::kMaxListed) + 5;
  const long before = soak::heap_allocations();
  for (long k = 0; k < switches; ++k) {
    stats.switch_event.time_s = static_cast<double>(k);
    stats.clip = static_cast<int>(k % 2);
    log.add(stats, 1.0);
  }
  CHECK(soak::heap_allocations() - before == 0);  // a growing list reallocated at 4096, 8192, ...
  CHECK(log.switch_count() == switches);
  const std::vector<food::SwitchEvent> listed = log.listed_switches();
  REQUIRE(listed.size() == app::ClipLog::kMaxListed);
  CHECK(listed.front().time_s == static_cast<double>(switches - static_cast<long>(app::ClipLog::kMaxListed)));
  CHECK(listed.back().time_s == static_cast<double>(switches - 1));
  std::ostringstream out;
  log.print(out);
  CHECK(out.str().rfind("switches " + std::to_string(switches) + "\n(the last 4096 listed)\n", 0) == 0);
}
