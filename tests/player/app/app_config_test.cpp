#include <catch2/catch.hpp>

#include "atlas/diagnostics.hpp"
#include "player/config/app_config.hpp"
#include "tests/support/temp_dir.hpp"

using namespace np;

namespace {

std::string first_error(const std::string& yaml_text, std::size_t* count = nullptr) {
  Diagnostics diag;
  const auto doc = yaml::load_string(yaml_text, "k.yaml", diag);
  REQUIRE(doc);
  config::read_app_config(*doc, diag);
  if (count != nullptr) *count = diag.size();
  return diag.empty() ? "" : format(diag.items().front());
}

}  // namespace

TEST_CASE("app config: absent keys take the documented defaults", "[app][config]") {
  Diagnostics diag;
  const auto doc = yaml::load_string("model: {}\n", "k.yaml", diag);
  REQUIRE(doc);
  const config::AppConfig c = config::read_app_config(*doc, diag);
  CHECK(diag.empty());
  CHECK(c.display.fps == 60.0);
  CHECK(c.backends.size() == 3);
  CHECK(c.kiosk.idle_s == 90.0);
  CHECK(c.mapper.keyboard.max_tilt_deg == 30.0);
}

TEST_CASE("app config: an unknown key is reported with line:column and a suggestion", "[app][config]") {
  const std::string e = first_error("display:\n  fullscreen: true\natlass: x\n");
  CHECK(e.rfind("k.yaml:3:1:", 0) == 0);
  CHECK(e.find("atlass") != std::string::npos);
  CHECK(e.find("atlas") != std::string::npos);
  const std::string nested = first_error("input:\n  keyboard:\n    max_tilt: 20\n");
  CHECK(nested.rfind("k.yaml:3:5:", 0) == 0);
  CHECK(nested.find("max_tilt_deg") != std::string::npos);  // did you mean
}

TEST_CASE("app config: wrong values name their place and the fix", "[app][config]") {
  std::size_t n = 0;
  const std::string backend = first_error("input:\n  backends: wiimote, joystick\n", &n);
  CHECK(backend.rfind("k.yaml:2:13:", 0) == 0);
  CHECK(backend.find("joystick") != std::string::npos);
  CHECK(n == 1);
  const std::string fps = first_error("display: {fps: 2}\n");
  CHECK(fps.rfind("k.yaml:1:16:", 0) == 0);
  const std::string key = first_error("kiosk:\n  reset_key: q\n");
  CHECK(key.rfind("k.yaml:2:14:", 0) == 0);
  const std::string colour = first_error("view:\n  food_base: [1, 0.5]\n");
  CHECK(colour.rfind("k.yaml:2:14:", 0) == 0);
  const std::string scale = first_error("view:\n  render_scale: 0.1\n");
  CHECK(scale.rfind("k.yaml:2:17:", 0) == 0);
  CHECK(scale.find("render_scale") != std::string::npos);
  CHECK(first_error("view:\n  render_scale: 0.5\n").empty());
  // Windows and frames stop at a 4K display's side.
  CHECK(first_error("display: {width_px: 4096, height_px: 2160}\n").empty());
  CHECK(first_error("display: {width_px: 4097}\n").find("display.width_px") != std::string::npos);
}

TEST_CASE("app config: relative paths are relative to the config file", "[app][config]") {
  test::TempDir dir("appcfg");
  const auto file = dir.write("kiosk.yaml", "atlas: ../data/atlas\nkiosk: {attract_trace: traces/stir.trace}\n");
  const config::AppConfig c = config::load_app_config(file);
  CHECK(c.atlas == dir.path() / "../data/atlas");
  CHECK(c.kiosk.attract_trace == dir.path() / "traces/stir.trace");
}

TEST_CASE("the shipped kiosk.yaml loads - model section included", "[app][config]") {
  const config::PlayerConfig c = config::load_player_config(test::source_dir() / "configs" / "kiosk.yaml");
  CHECK(c.app.display.fullscreen);
  CHECK_FALSE(c.app.kiosk.attract_trace.empty());
  CHECK(c.model.pan.radius_m == 0.1625);
}

TEST_CASE("a bad kiosk.yaml is exit 2 with one line", "[app][config]") {
  test::TempDir dir("appcfg");
  const auto file = dir.write("kiosk.yaml", "display:\n  fulscreen: true\nmodel:\n  pan: {radius_m: -1}\n");
  try {
    config::load_player_config(file);
    FAIL("no error");
  } catch (const UserError& e) {
    CHECK(e.code() == ExitCode::kBadInput);
    const std::string what = e.what();
    CHECK(what.find("kiosk.yaml:2:3:") != std::string::npos);
    CHECK(what.find('\n') == std::string::npos);
    CHECK(what.find("more problem") != std::string::npos);  // the model's error is counted too
  }
}
