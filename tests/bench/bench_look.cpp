// bench_look: what a visitor sees, measured. Replays every trace in data/traces (headless EGL,
// 1280x720, the thesis's 317-cell grid) with an atlas and draws every 10th frame in the
// renderer's mask mode (Renderer::set_mask_mode). Prints CSV, one row per trace:
//   atlas,trace,frames_measured,food_px,strand_share_mean,strand_share_min,textured_min,
//   base_only_px_max,outline_dent_max_deg
// strand_share: mean share of a food pixel's colour that comes from strands; textured: share of
// food pixels at least half strand; base_only_px: food pixels with under 5 % strand; the outline
// dent is the deepest inward turn of the food's outline over 8-pixel chords (a staircase of
// cells: ~90 at every inner corner; a real pile's own concave bends count too).
// Usage: bench_look [ATLAS_DIR=data/atlas] [FRAMES=300]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "atlas/manifest_images.hpp"
#include "player/app/frame_driver.hpp"
#include "player/app/session_setup.hpp"
#include "player/input/replay_source.hpp"
#include "player/view/atlas_texture.hpp"
#include "player/view/gl_context.hpp"
#include "player/view/renderer.hpp"
#include "tests/player/view/look_metrics.hpp"

namespace fs = std::filesystem;

namespace {

constexpr int kWidth = 1280;
constexpr int kHeight = 720;

struct TraceLook {
  int measured = 0;
  double food_px = 0.0;
  double share_sum = 0.0;
  double share_min = 1.0;
  double textured_min = 1.0;
  int base_only_max = 0;
  double turn_max = 0.0;
};

void add_frame(TraceLook& r, const std::vector<std::uint8_t>& px) {
  const np::test::MaskStats m = np::test::measure_mask(px, kWidth, kHeight);
  if (m.food_px == 0) return;
  ++r.measured;
  r.food_px += m.food_px;
  r.share_sum += m.strand_share;
  r.share_min = std::min(r.share_min, m.strand_share);
  r.textured_min = std::min(r.textured_min, static_cast<double>(m.textured_px) / m.food_px);
  r.base_only_max = std::max(r.base_only_max, m.base_only_px);
  r.turn_max = std::max(r.turn_max, np::test::outline_max_dent_deg(px, kWidth, kHeight, 8));
}

TraceLook measure_trace(const np::atlas::LoadedAtlas& atlas, const np::view::AtlasTexture& texture, np::view::GlContext& gl,
                        const np::input::Trace& trace, int frames) {
  const np::food::Model model = np::food::compile_model(np::food::ModelConfig{}, np::app::atlas_loop(atlas.manifest));
  np::view::Renderer renderer(model, &texture, np::view::RenderSettings{});
  renderer.set_mask_mode(true);
  np::app::FrameDriver driver(model, np::input::MapperSettings{});
  np::input::ReplaySource source(trace, false);
  std::vector<np::input::InputEvent> events;
  std::vector<std::uint8_t> px;
  TraceLook r;
  for (int k = 1; k <= frames; ++k) {
    events.clear();
    source.poll(k * trace.dt_s, events);
    const np::input::FrameInput& in = driver.advance(events, k * trace.dt_s, trace.dt_s);
    if (k % 10 != 0) continue;
    const np::view::FrameView fv{&model, &driver.state(), in.motion.orientation, driver.spatula(),
                                 np::food::clock_frame(driver.state())};
    renderer.prepare(fv);
    renderer.draw(fv, gl.framebuffer(), kWidth, kHeight);
    gl.present();
    gl.read_pixels(px);
    add_frame(r, px);
  }
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  const fs::path source = NP_BENCH_SOURCE_DIR;
  const fs::path atlas_dir = argc > 1 ? fs::path(argv[1]) : source / "data" / "atlas";
  const int frames = argc > 2 ? std::max(10, std::atoi(argv[2])) : 300;
  const np::atlas::LoadedAtlas atlas = np::atlas::load_atlas(atlas_dir);
  auto gl = np::view::create_headless_context({kWidth, kHeight});
  const np::view::AtlasTexture texture(atlas);
  std::vector<fs::path> traces;
  for (const auto& e : fs::directory_iterator(source / "data" / "traces")) {
    if (e.path().extension() == ".trace") traces.push_back(e.path());
  }
  std::sort(traces.begin(), traces.end());
  std::printf("atlas,trace,frames_measured,food_px,strand_share_mean,strand_share_min,textured_min,base_only_px_max,"
              "outline_dent_max_deg\n");
  for (const fs::path& t : traces) {
    const TraceLook r = measure_trace(atlas, texture, *gl, np::input::read_trace(t), frames);
    const int n = std::max(1, r.measured);
    std::printf("%s,%s,%d,%.0f,%.4f,%.4f,%.4f,%d,%.1f\n", atlas_dir.filename().c_str(), t.stem().c_str(), r.measured,
                r.food_px / n, r.share_sum / n, r.share_min, r.textured_min, r.base_only_max, r.turn_max);
    std::fflush(stdout);
  }
  return 0;
}
