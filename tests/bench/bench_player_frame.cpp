// bench_player_frame: the player's whole frame, headless (EGL; Mesa llvmpipe on a machine with no
// GPU) at 1280x720, for the thesis's 317-cell grid and a 128x128 grid, driven by the shipped
// shake trace (looping) so the model does real work every frame. Prints CSV:
//   grid,width,height,stage,mean_s,p99_s
// one row per stage (input, the model's table-4.1 stages, mapping, mesh, draw, present, frame,
// and model_total = the whole model step), then a `fps` row per grid whose mean_s column holds
// frames per second from the mean frame time and p99_s the fps at the p99 frame time, and a
// `setup` row: seconds to compile the model and build the renderer (both columns).
// Usage: bench_player_frame [FRAMES=200] [ATLAS_DIR] [RENDER_SCALE=1] [GRIDS=21,128]  (default
// atlas: data/atlas, else a generated one; RENDER_SCALE is kiosk.yaml's view.render_scale; GRIDS
// the grid_points_across values to run, comma-separated)
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "atlas/manifest_images.hpp"
#include "player/app/frame_driver.hpp"
#include "player/app/session_setup.hpp"
#include "player/app/stage_timer.hpp"
#include "player/input/replay_source.hpp"
#include "player/view/atlas_texture.hpp"
#include "player/view/gl_context.hpp"
#include "player/view/renderer.hpp"
#include "tests/player/app/tiny_atlas.hpp"

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using np::app::Row;

namespace {

constexpr int kWidth = 1280;
constexpr int kHeight = 720;

void bench_grid(int points_across, int frames, const np::atlas::LoadedAtlas& atlas, np::view::GlContext& gl,
                const np::input::Trace& trace, float render_scale) {
  const Clock::time_point setup_start = Clock::now();
  np::food::ModelConfig cfg;
  cfg.pan.grid_points_across = points_across;
  const np::food::Model model = np::food::compile_model(cfg, np::app::atlas_loop(atlas.manifest));
  np::view::AtlasTexture texture(atlas);
  np::view::RenderSettings look;
  look.render_scale = render_scale;
  np::view::Renderer renderer(model, &texture, look);
  const double setup_s = np::app::seconds_between(setup_start, Clock::now());
  np::app::FrameDriver driver(model, np::input::MapperSettings{});
  np::input::ReplaySource source(trace, true);
  np::app::StageTimer timer(static_cast<std::size_t>(frames));
  std::vector<double> model_total;
  model_total.reserve(static_cast<std::size_t>(frames));
  std::vector<np::input::InputEvent> events;
  events.reserve(1024);
  const double dt = trace.dt_s;
  const int warmup = 20;
  for (int k = 1; k <= warmup + frames; ++k) {
    std::array<double, static_cast<int>(Row::kCount)> t{};
    const Clock::time_point t0 = Clock::now();
    events.clear();
    source.poll(k * dt, events);
    const np::input::FrameInput& in = driver.advance(events, k * dt, dt);
    const Clock::time_point t1 = Clock::now();
    const np::food::Stats& st = driver.stats();
    t[static_cast<int>(Row::kInput)] = std::max(0.0, np::app::seconds_between(t0, t1) - st.total_s);
    const auto stage = [&](np::food::Stage s) { return st.stage_s[static_cast<int>(s)]; };
    t[static_cast<int>(Row::kPanSurface)] = stage(np::food::Stage::kPanSurface);
    t[static_cast<int>(Row::kToolSurface)] = stage(np::food::Stage::kToolSurface);
    t[static_cast<int>(Row::kCollapseSurface)] = stage(np::food::Stage::kCollapseSurface);
    t[static_cast<int>(Row::kApply)] = stage(np::food::Stage::kApply);
    t[static_cast<int>(Row::kParticles)] = stage(np::food::Stage::kParticles);
    t[static_cast<int>(Row::kMapping)] = stage(np::food::Stage::kMapping);
    np::view::FrameView fv;
    fv.model = &model;
    fv.state = &driver.state();
    fv.orientation = in.motion.orientation;
    fv.spatula = driver.spatula();
    fv.clock_frame = np::food::clock_frame(driver.state());
    const Clock::time_point t2 = Clock::now();
    renderer.prepare(fv);
    const Clock::time_point t3 = Clock::now();
    renderer.draw(fv, gl.framebuffer(), kWidth, kHeight);
    const Clock::time_point t4 = Clock::now();
    gl.present();
    const Clock::time_point t5 = Clock::now();
    t[static_cast<int>(Row::kMesh)] = np::app::seconds_between(t2, t3);
    t[static_cast<int>(Row::kDraw)] = np::app::seconds_between(t3, t4);
    t[static_cast<int>(Row::kPresent)] = np::app::seconds_between(t4, t5);
    t[static_cast<int>(Row::kFrame)] = np::app::seconds_between(t0, t5);
    if (k > warmup) {
      timer.add(t);
      model_total.push_back(st.total_s);
    }
  }
  const std::string across = std::to_string(points_across);
  const std::string grid = across + "x" + across + "_" + std::to_string(model.cell_count()) + "cells";
  std::printf("%s,%d,%d,setup,%.4e,%.4e\n", grid.c_str(), kWidth, kHeight, setup_s, setup_s);
  for (int r = 0; r < static_cast<int>(Row::kCount); ++r) {
    const np::app::RowSummary s = timer.summary(static_cast<Row>(r));
    std::printf("%s,%d,%d,%s,%.4e,%.4e\n", grid.c_str(), kWidth, kHeight, np::app::row_name(static_cast<Row>(r)), s.mean_s, s.p99_s);
  }
  double sum = 0.0;
  for (double v : model_total) sum += v;
  std::vector<double> sorted = model_total;
  std::sort(sorted.begin(), sorted.end());
  const double p99 = sorted.empty() ? 0.0 : sorted[static_cast<std::size_t>(0.99 * static_cast<double>(sorted.size() - 1))];
  std::printf("%s,%d,%d,model_total,%.4e,%.4e\n", grid.c_str(), kWidth, kHeight, sum / static_cast<double>(sorted.size()), p99);
  const np::app::RowSummary f = timer.summary(Row::kFrame);
  std::printf("%s,%d,%d,fps,%.2f,%.2f\n", grid.c_str(), kWidth, kHeight, timer.fps(), f.p99_s > 0 ? 1.0 / f.p99_s : 0.0);
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::max(10, std::atoi(argv[1])) : 200;
  fs::path atlas_dir = argc > 2 ? fs::path(argv[2]) : fs::path(NP_BENCH_SOURCE_DIR) / "data" / "atlas";
  const fs::path tmp = fs::temp_directory_path() / "noodlepan-bench-atlas";
  if (!fs::exists(atlas_dir / "atlas.json")) {
    np::test::TinyAtlasSpec spec;
    spec.frame_count = 64;
    spec.frame_px = 256;
    spec.cols = 8;
    spec.rows = 8;
    atlas_dir = np::test::write_tiny_atlas(tmp, spec);
    std::fprintf(stderr, "bench_player_frame: no data/atlas, using a generated %d-frame %dpx atlas\n", spec.frame_count, spec.frame_px);
  }
  const np::atlas::LoadedAtlas atlas = np::atlas::load_atlas(atlas_dir);
  const np::input::Trace trace =
      np::input::read_trace(fs::path(NP_BENCH_SOURCE_DIR) / "data" / "traces" / "shake.trace");
  auto gl = np::view::create_headless_context({kWidth, kHeight});
  std::fprintf(stderr, "bench_player_frame: %s, %d frames per grid\n", gl->describe().c_str(), frames);
  std::printf("grid,width,height,stage,mean_s,p99_s\n");
  const float scale = argc > 3 ? std::clamp(static_cast<float>(std::atof(argv[3])), 0.25f, 1.0f) : 1.0f;
  std::istringstream grids(argc > 4 ? argv[4] : "21,128");
  for (std::string g; std::getline(grids, g, ',');) {
    const int across = std::atoi(g.c_str());
    // Grids past the config's cap are allowed here: they measure why the cap is where it is.
    if (across < 3 || across > 4 * np::food::PanConfig::kMaxGridPointsAcross) {
      std::fprintf(stderr, "bench_player_frame: grid %s is out of range (fix: 3..%d)\n", g.c_str(),
                   4 * np::food::PanConfig::kMaxGridPointsAcross);
      return 2;
    }
    bench_grid(across, frames, atlas, *gl, trace, scale);
  }
  std::error_code ec;
  fs::remove_all(tmp, ec);
  return 0;
}
