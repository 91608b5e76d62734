// What a visitor sees, measured on real headless frames (EGL, Mesa llvmpipe) in the renderer's
// mask mode: strands over the whole food, never the base colour alone, a smooth outline.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "player/view/atlas_texture.hpp"
#include "player/view/gl_context.hpp"
#include "player/view/renderer.hpp"
#include "tests/player/app/tiny_atlas.hpp"
#include "tests/player/view/look_metrics.hpp"
#include "tests/support/temp_dir.hpp"

using namespace np;

namespace {

constexpr int kW = 640;
constexpr int kH = 360;

// A dense atlas: strands 2.5 px apart, 3 px wide, across the whole frame.
test::TinyAtlasSpec dense_spec() {
  test::TinyAtlasSpec s;
  s.frame_px = 96;
  s.strands = 36;
  s.length = 1.4;
  return s;
}

struct LookScene {
  test::TempDir dir{"look"};
  atlas::LoadedAtlas atlas;
  std::unique_ptr<view::GlContext> gl = view::create_headless_context({kW, kH});
  std::unique_ptr<view::AtlasTexture> texture;
  food::Model model = food::compile_model(food::ModelConfig{});
  food::State state = food::initial_state(model);
  std::unique_ptr<view::Renderer> renderer;

  explicit LookScene(const test::TinyAtlasSpec& spec) : atlas(atlas::load_atlas(test::write_tiny_atlas(dir / "atlas", spec))) {
    texture = std::make_unique<view::AtlasTexture>(atlas);
    renderer = std::make_unique<view::Renderer>(model, texture.get(), view::RenderSettings{});
  }

  std::vector<std::uint8_t> render(bool mask, const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity()) {
    const view::FrameView fv{&model, &state, q, {}, 0.0};
    renderer->set_mask_mode(mask);
    renderer->prepare(fv);
    renderer->draw(fv, gl->framebuffer(), kW, kH);
    gl->present();
    std::vector<std::uint8_t> px;
    gl->read_pixels(px);
    return px;
  }

  // Steps the model with the pan held tilted, so the food slides and piles to one side.
  Eigen::Quaterniond tilt_and_settle(double deg, int frames) {
    const Eigen::Quaterniond q(Eigen::AngleAxisd(deg * std::numbers::pi / 180.0, Eigen::Vector3d::UnitY()));
    food::Scratch scratch = food::make_scratch(model);
    food::Stats stats;
    food::PanMotion motion;
    motion.orientation = q;
    for (int k = 0; k < frames; ++k) food::step(model, state, scratch, stats, motion, food::SpatulaInput{});
    return q;
  }
};

// An oval pile off the pan's centre, well inside the wall: its outline crosses the 21 x 21
// grid's cells at every angle. `steepness` 1 is a paraboloid, larger flattens its top and
// steepens its sides.
void oval_pile(const food::Model& model, food::State& state, double steepness = 1.0, double height_m = 0.03) {
  for (int c = 0; c < model.cell_count(); ++c) {
    const Eigen::Vector2d p = model.position_m[static_cast<std::size_t>(c)];
    const double r2 = std::pow((p.x() - 0.02) / 0.11, 2) + std::pow((p.y() + 0.01) / 0.08, 2);
    state.height_m[static_cast<std::size_t>(c)] = height_m * std::clamp(steepness * (1.0 - r2), 0.0, 1.0);
  }
}

}  // namespace

TEST_CASE("look: strands cover at least 90 % of the food with a dense atlas, level and tilted", "[view][gl][look]") {
  LookScene s(dense_spec());
  const test::MaskStats level = test::measure_mask(s.render(true), kW, kH);
  INFO("level: food " << level.food_px << " px, strand share " << level.strand_share);
  REQUIRE(level.food_px > 20000);
  CHECK(level.strand_share >= 0.90);
  const Eigen::Quaterniond q = s.tilt_and_settle(-20.0, 90);
  const test::MaskStats tilted = test::measure_mask(s.render(true, q), kW, kH);
  INFO("tilted: food " << tilted.food_px << " px, strand share " << tilted.strand_share << ", base only " << tilted.base_only_px);
  REQUIRE(tilted.food_px > 15000);
  CHECK(tilted.strand_share >= 0.90);
  CHECK(tilted.base_only_px == 0);  // no pixel of the food shows the base colour alone
}

TEST_CASE("look: with the shipped atlas strands cover at least 90 % of the food at 1280x720, level and tilted", "[view][gl][look]") {
  const atlas::LoadedAtlas shipped = atlas::load_atlas(test::source_dir() / "data" / "atlas");
  auto gl = view::create_headless_context({1280, 720});
  const view::AtlasTexture texture(shipped);
  food::ModelConfig cfg;
  const food::Model model = food::compile_model(cfg);
  food::State state = food::initial_state(model);
  view::Renderer renderer(model, &texture, view::RenderSettings{});
  renderer.set_mask_mode(true);
  const auto measure = [&](const Eigen::Quaterniond& q, double frame) {
    const view::FrameView fv{&model, &state, q, {}, frame};
    renderer.prepare(fv);
    renderer.draw(fv, gl->framebuffer(), 1280, 720);
    gl->present();
    std::vector<std::uint8_t> px;
    gl->read_pixels(px);
    return test::measure_mask(px, 1280, 720);
  };
  const test::MaskStats level = measure(Eigen::Quaterniond::Identity(), 0.0);
  INFO("level: " << level.food_px << " food px, strand share " << level.strand_share);
  REQUIRE(level.food_px > 100000);
  CHECK(level.strand_share >= 0.90);
  // Tilted 20 degrees to the left for 1.5 s: the food piles against the wall.
  const Eigen::Quaterniond q(Eigen::AngleAxisd(-20.0 * std::numbers::pi / 180.0, Eigen::Vector3d::UnitY()));
  food::Scratch scratch = food::make_scratch(model);
  food::Stats stats;
  food::PanMotion motion;
  motion.orientation = q;
  for (int k = 0; k < 90; ++k) food::step(model, state, scratch, stats, motion, food::SpatulaInput{});
  const test::MaskStats tilted = measure(q, 0.5 * (texture.frame_count() - 1));
  INFO("tilted: " << tilted.food_px << " food px, strand share " << tilted.strand_share << ", base-only " << tilted.base_only_px);
  CHECK(tilted.strand_share >= 0.90);
}

TEST_CASE("look: view.render_scale draws the scene smaller and scales it up to the whole frame", "[view][gl][look]") {
  LookScene s(dense_spec());
  const auto a = s.render(false);
  const test::MaskStats ma = test::measure_mask(s.render(true), kW, kH);
  view::RenderSettings settings;
  settings.render_scale = 0.5f;
  s.renderer = std::make_unique<view::Renderer>(s.model, s.texture.get(), settings);
  const auto b = s.render(false);
  const test::MaskStats mb = test::measure_mask(s.render(true), kW, kH);
  REQUIRE(a.size() == b.size());
  // The same picture, softer: the food lands on the same pixels, and most pixels differ only a little.
  INFO("food px: full " << ma.food_px << ", half scale " << mb.food_px);
  REQUIRE(ma.food_px > 20000);
  CHECK(std::abs(mb.food_px - ma.food_px) < 0.03 * ma.food_px);
  int close = 0, differ = 0;
  for (std::size_t k = 0; k < a.size(); k += 4) {
    const int d = std::abs(a[k] - b[k]) + std::abs(a[k + 1] - b[k + 1]) + std::abs(a[k + 2] - b[k + 2]);
    close += d < 30;
    differ += d > 0;
  }
  CHECK(close > 0.9 * kW * kH);
  CHECK(differ > 1000);  // it did draw at another size
}

TEST_CASE("look: the food's outline is smooth at sub-cell scale, level and under a tilt", "[view][gl][look]") {
  LookScene s(dense_spec());
  oval_pile(s.model, s.state);
  const auto level = s.render(true);
  CHECK(test::measure_mask(level, kW, kH).outline_px > 20000);
  // A grid cell is 1.6 cm, about 20 px here: a staircase of cells dents the outline by ~90
  // degrees at each inner corner; the oval is convex, so a smooth outline has no dent beyond
  // the pixels' own steps.
  const double turn_level = test::outline_max_dent_deg(level, kW, kH, 8);
  const Eigen::Quaterniond q(Eigen::AngleAxisd(-20.0 * std::numbers::pi / 180.0, Eigen::Vector3d::UnitY()));
  const auto tilted_px = s.render(true, q);
  int tx = 0, ty = 0;
  const double turn_tilted = test::outline_max_dent_deg(tilted_px, kW, kH, 8, &tx, &ty);
  UNSCOPED_INFO("tilted worst at " << tx << "," << ty);
  INFO("deepest outline dent: level " << turn_level << " deg, tilted " << turn_tilted << " deg");
  CHECK(turn_level < 20.0);
  CHECK(turn_tilted < 20.0);
}

TEST_CASE("look: towards the rim the food breaks up into strands over the pan", "[view][gl][look]") {
  LookScene s(dense_spec());
  oval_pile(s.model, s.state);
  const test::MaskStats m = test::measure_mask(s.render(true), kW, kH);
  // Inside the outline but not drawn as food: gaps between strand ends at the rim, where the
  // pan shows through. A blob edge would have none.
  INFO("outline " << m.outline_px << " px, food " << m.food_px << " px");
  CHECK(m.food_px < m.outline_px);
  CHECK(m.food_px > 0.8 * m.outline_px);
}

TEST_CASE("look: the pile casts a shadow on the pan away from the light", "[view][gl][look]") {
  LookScene s(dense_spec());
  s.state.existence_visible = 0;  // no loose pieces on the floor: only the food and the pan
  const view::Camera cam = view::Camera::make(view::RenderSettings{}.camera, kW, kH);
  std::fill(s.state.height_m.begin(), s.state.height_m.end(), 0.0);
  const auto bare = s.render(false);
  oval_pile(s.model, s.state, 6.0, 0.06);  // 6 cm high with steep sides: a 4 cm shadow
  const auto with_pile = s.render(false);
  const auto mask = s.render(true);
  // The light comes from -x -y, 55 degrees up: some of the pan the camera sees beside the pile
  // lies in its shadow, darker than bare, on the pile's far side from the light (+x in the
  // image); no pan pixel gets brighter.
  int darker = 0, brighter = 0;
  double sum_x = 0.0;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const std::size_t k = 4 * (static_cast<std::size_t>(y) * kW + x);
      if (mask[k] >= 128 || mask[k + 2] >= 128) continue;  // the food itself
      const int a = with_pile[k] + with_pile[k + 1] + with_pile[k + 2], b = bare[k] + bare[k + 1] + bare[k + 2];
      if (b < 60) continue;  // background, not the pan
      if (a < 0.8 * b) {
        ++darker;
        sum_x += x;
      }
      brighter += a > 1.05 * b + 3;
    }
  }
  const Eigen::Vector2d pile_px = *cam.project(Eigen::Vector3d(0.02, -0.01, 0.0), kW, kH);
  INFO(darker << " pan pixels in shadow (mean x " << sum_x / std::max(1, darker) << ", pile centre x " << pile_px.x() << "), "
              << brighter << " brighter");
  CHECK(darker > 50);  // 106 here: the shadow's core, at the grid's soft resolution
  CHECK(sum_x / std::max(1, darker) > pile_px.x());
  CHECK(brighter == 0);
}

TEST_CASE("look metrics: the dent measure tells a staircase of cells from a smooth outline", "[view][look]") {
  const int w = 320, h = 240;
  std::vector<std::uint8_t> smooth(4 * w * h, 0), stairs(4 * w * h, 0);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const double dx = x - 160.5, dy = y - 120.5;
      smooth[4 * (y * w + x)] = dx * dx / (100.0 * 100.0) + dy * dy / (70.0 * 70.0) <= 1.0 ? 255 : 0;
      // The same oval drawn as whole 20 px cells, the old renderer's mesh of grid quads.
      const double cx = (std::floor(x / 20.0) + 0.5) * 20.0 - 160.5, cy = (std::floor(y / 20.0) + 0.5) * 20.0 - 120.5;
      stairs[4 * (y * w + x)] = cx * cx / (100.0 * 100.0) + cy * cy / (70.0 * 70.0) <= 1.0 ? 255 : 0;
    }
  }
  const double d_smooth = test::outline_max_dent_deg(smooth, w, h, 8);
  const double d_stairs = test::outline_max_dent_deg(stairs, w, h, 8);
  INFO("smooth " << d_smooth << " deg, staircase " << d_stairs << " deg");
  CHECK(d_smooth < 20.0);
  CHECK(d_stairs > 60.0);
}
