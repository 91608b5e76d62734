// Real frames from the real renderer: headless EGL (Mesa llvmpipe), 320x240, the tests' tiny atlas.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "player/view/atlas_texture.hpp"
#include "player/view/gl_context.hpp"
#include "player/view/renderer.hpp"
#include "tests/player/app/tiny_atlas.hpp"
#include "tests/support/temp_dir.hpp"

using namespace np;

namespace {

constexpr int kW = 320;
constexpr int kH = 240;

struct Scene {
  test::TempDir dir{"render"};
  atlas::LoadedAtlas atlas = atlas::load_atlas(test::write_tiny_atlas(dir / "atlas"));
  std::unique_ptr<view::GlContext> gl = view::create_headless_context({kW, kH});
  view::AtlasTexture texture{atlas};
  food::Model model = food::compile_model(food::ModelConfig{});
  food::State state = food::initial_state(model);
  view::Renderer renderer{model, &texture, view::RenderSettings{}};

  std::vector<std::uint8_t> render(const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity(), double frame = 0.0) {
    view::FrameView fv;
    fv.model = &model;
    fv.state = &state;
    fv.orientation = q;
    fv.clock_frame = frame;
    renderer.prepare(fv);
    renderer.draw(fv, gl->framebuffer(), kW, kH);
    gl->present();
    std::vector<std::uint8_t> px;
    gl->read_pixels(px);
    return px;
  }
};

const std::uint8_t* at(const std::vector<std::uint8_t>& px, int x, int y) { return px.data() + 4 * (y * kW + x); }

bool is_background(const std::uint8_t* p) {
  const view::RenderSettings s;
  return std::abs(p[0] - std::lround(s.background.x() * 255)) <= 1 && std::abs(p[1] - std::lround(s.background.y() * 255)) <= 1 &&
         std::abs(p[2] - std::lround(s.background.z() * 255)) <= 1;
}

// Mean row of the non-background pixels in columns [x0, x1).
double mean_row(const std::vector<std::uint8_t>& px, int x0, int x1) {
  double sum = 0.0;
  int n = 0;
  for (int y = 0; y < kH; ++y) {
    for (int x = x0; x < x1; ++x) {
      if (!is_background(at(px, x, y))) {
        sum += y;
        ++n;
      }
    }
  }
  return n > 0 ? sum / n : -1.0;
}

}  // namespace

TEST_CASE("headless frame: noodles in the pan's middle - background at the corners", "[view][gl]") {
  Scene s;
  const auto px = s.render();
  CHECK(is_background(at(px, 0, 0)));
  CHECK(is_background(at(px, kW - 1, 0)));
  // The tiny atlas's cream strands cross the middle of the food: some of its pixels are bright
  // and warm (red well above blue; the pan is grey).
  int warm = 0;
  for (int y = 120; y < 160; ++y) {
    for (int x = kW / 2 - 30; x < kW / 2 + 30; ++x) warm += at(px, x, y)[0] > 120 && at(px, x, y)[0] > at(px, x, y)[2] + 40;
  }
  INFO(warm << " warm pixels of 2400");
  CHECK(warm > 300);
}

TEST_CASE("the same state renders to identical pixels", "[view][gl]") {
  Scene s;
  const auto a = s.render();
  const auto b = s.render();
  CHECK(a == b);
}

TEST_CASE("the noodle clock's frame selects the atlas layer", "[view][gl]") {
  Scene s;
  const auto f0 = s.render(Eigen::Quaterniond::Identity(), 0.0);
  const auto f3 = s.render(Eigen::Quaterniond::Identity(), 3.0);
  const auto f0_again = s.render(Eigen::Quaterniond::Identity(), 0.0);
  int differing = 0;
  for (std::size_t i = 0; i < f0.size(); i += 4) differing += f0[i] != f3[i] || f0[i + 1] != f3[i + 1];
  CHECK(differing > 500);  // strands turned by 90 degrees cover other pixels
  CHECK(f0 == f0_again);
}

TEST_CASE("the pan's tilt is visible: the lowered side moves down the screen", "[view][gl]") {
  Scene s;
  const auto level = s.render();
  const double l0 = mean_row(level, 0, kW / 3);
  const double r0 = mean_row(level, 2 * kW / 3, kW);
  CHECK(l0 == Approx(r0).margin(0.5));  // symmetric when level
  const Eigen::Quaterniond left_down(Eigen::AngleAxisd(-25.0 * std::numbers::pi / 180.0, Eigen::Vector3d::UnitY()));
  const auto tilted = s.render(left_down);
  const double l1 = mean_row(tilted, 0, kW / 3);
  const double r1 = mean_row(tilted, 2 * kW / 3, kW);
  CHECK(l1 > r1 + 5.0);
}

TEST_CASE("a notice line is drawn over the scene", "[view][gl]") {
  Scene s;
  const auto plain = s.render();
  s.renderer.set_notice("Connect a controller");
  const auto noticed = s.render();
  int changed_top = 0;
  for (int y = 0; y < 50; ++y) {
    for (int x = 0; x < kW; ++x) changed_top += at(plain, x, y)[0] != at(noticed, x, y)[0];
  }
  CHECK(changed_top > 500);
}
