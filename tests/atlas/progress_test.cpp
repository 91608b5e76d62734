#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>
#include <sstream>

#include "atlas/progress.hpp"

TEST_CASE("JSON progress writes parseable progress events and a final 100%", "[progress]") {
  std::ostringstream bar, json;
  {
    np::Progress p("simulate", 10, np::ProgressMode::kJson, bar, json);
    for (int i = 0; i <= 10; ++i) p.update(i);
    p.finish();
  }
  CHECK(bar.str().empty());
  std::istringstream lines(json.str());
  std::string line, last;
  int count = 0;
  while (std::getline(lines, line)) {
    const auto j = nlohmann::json::parse(line);
    CHECK(j.at("event") == "progress");
    CHECK(j.at("task") == "simulate");
    CHECK(j.at("total") == 10);
    last = line;
    ++count;
  }
  // Throttled: the first update and the final one, not eleven lines.
  CHECK(count == 2);
  const auto j = nlohmann::json::parse(last);
  CHECK(j.at("done") == 10);
  CHECK(j.at("fraction").get<double>() == 1.0);
}

TEST_CASE("bar progress draws on the bar stream and ends its line", "[progress]") {
  std::ostringstream bar, json;
  np::Progress p("render", 4, np::ProgressMode::kBar, bar, json);
  p.update(2);
  p.finish();
  CHECK(json.str().empty());
  CHECK(bar.str().find("100%") != std::string::npos);
  CHECK(bar.str().back() == '\n');
}

TEST_CASE("none mode prints nothing and quiet overrides any mode", "[progress]") {
  std::ostringstream bar, json;
  np::Progress p("x", 3, np::ProgressMode::kNone, bar, json);
  p.update(1);
  p.event("done", {{"path", "a"}});
  p.finish();
  CHECK(bar.str().empty());
  CHECK(json.str().empty());
  CHECK(np::resolve_progress_mode(np::ProgressMode::kJson, true) == np::ProgressMode::kNone);
  np::ProgressMode m{};
  CHECK(np::parse_progress_mode("json", m));
  CHECK(m == np::ProgressMode::kJson);
  CHECK_FALSE(np::parse_progress_mode("xml", m));
}
