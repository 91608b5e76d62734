// bench_clip_io: cost of writing and reading clip.h5 (streaming writer with per-frame appends and
// checkpoints, then read_clip), for clips the size of the paper scene, 200 x 24 and 1000 x 40
// masses, 280 frames each. Positions are smooth synthetic noodle shapes (so deflate sees
// realistic data). Prints CSV:
//   case,masses,frames,write_s,write_ms_per_frame,read_s,file_mb,raw_mb
// Usage: bench_clip_io [CASE]   (CASE: paper_50x6, 200x24 or 1000x40; default all)
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "bake/clip/clip_io.hpp"

namespace {

struct Case {
  const char* name;
  int strands;
  int masses_per_strand;
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

int main(int argc, char** argv) {
  const std::string only = argc > 1 ? argv[1] : "";  // optional: run one case by name
  const int frames = 280;
  const Case cases[] = {{"paper_50x6", 50, 6}, {"200x24", 200, 24}, {"1000x40", 1000, 40}};
  const auto dir = std::filesystem::temp_directory_path() / "noodlepan-bench-clip-io";
  std::filesystem::create_directories(dir);
  std::printf("case,masses,frames,write_s,write_ms_per_frame,read_s,file_mb,raw_mb\n");
  for (const Case& c : cases) {
    if (!only.empty() && only != c.name) continue;
    np::clip::ClipHeader h;
    h.generator = "bench_clip_io";
    h.scene_yaml = "scene: {name: bench}\n";
    h.fps = 28.0;
    h.pan_radius_m = 0.1625;
    h.wall_height_m = 0.064;
    h.tool_count = 2;
    for (int s = 0; s <= c.strands; ++s) h.strand_offsets.push_back(s * c.masses_per_strand);
    h.diameter_m.assign(static_cast<std::size_t>(c.strands), 0.002f);
    const int P = h.mass_count();
    std::vector<float> pos(static_cast<std::size_t>(P) * 3);
    std::vector<float> tools(6, 0.0f);
    std::vector<double> state(static_cast<std::size_t>(P) * 3, 0.001);
    const auto path = dir / (std::string(c.name) + ".h5");

    const auto t0 = std::chrono::steady_clock::now();
    {
      auto w = np::clip::ClipWriter::create(path, h);
      for (int f = 0; f < frames; ++f) {
        const double t = f / 28.0;
        for (int p = 0; p < P; ++p) {
          const int s = p / c.masses_per_strand;
          const int k = p % c.masses_per_strand;
          const double a = 0.37 * s + 0.2 * t;
          const auto i = static_cast<std::size_t>(p) * 3;
          pos[i] = static_cast<float>(0.1 * std::cos(a) + 0.01 * k * std::cos(a + 0.3 * s));
          pos[i + 1] = static_cast<float>(0.1 * std::sin(a) + 0.01 * k * std::sin(a + 0.3 * s));
          pos[i + 2] = static_cast<float>(0.001 + 0.002 * (s % 7) + 0.0001 * std::sin(t + k));
        }
        np::clip::FrameRecord r;
        r.time_s = t;
        r.positions = pos;
        r.tools = tools;
        w.append(r);
        if (f % 28 == 27) {  // a checkpoint per simulated second, as configs/paper.yaml does
          np::clip::Checkpoint cp;
          cp.frame_count = w.frame_count();
          cp.fields.push_back({"x", state, {}, 3});
          cp.fields.push_back({"v", state, {}, 3});
          cp.fields.push_back({"step", {}, {static_cast<std::uint64_t>(f)}, 1});
          w.write_checkpoint(cp);
        }
      }
      w.finalize();
    }
    const double write_s = seconds_since(t0);
    const auto t1 = std::chrono::steady_clock::now();
    const np::clip::Clip clip = np::clip::read_clip(path.string());
    const double read_s = seconds_since(t1);
    if (clip.frame_count() != frames) return 1;
    const double file_mb = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
    const double raw_mb = static_cast<double>(frames) * P * 3 * 4 / 1e6;
    std::printf("%s,%d,%d,%.4f,%.4f,%.4f,%.2f,%.2f\n", c.name, P, frames, write_s, 1e3 * write_s / frames, read_s,
                file_mb, raw_mb);
    std::filesystem::remove(path);
  }
  std::filesystem::remove_all(dir);
  return 0;
}
