// bench_sim: wall time of the noodle simulation on the scenes, as CSV.
//   bench_sim [--quick] [--threads N] [--phases] [--rest on|off] [--substeps N] [--steps-per-frame N]
//             [SCENE_FILTER]
// Columns: scene,threads,rest,masses,steps,wall_s,ns_per_mass_step,awake_share,interpenetrations,hash
// (awake_share = the mean over steps of the share of masses not at rest (solver.rest),
// interpenetrations = the max over all recorded frames, hash = state_hash at the end).
// "serving" is configs/serving.yaml's portion (450 x 25) with bench_sim's two chopsticks;
// "200x24-still" has no chopsticks (a pile that lands and lies: what solver.rest is for).
// --phases adds, on stderr, where the time went: phase,scene,threads,name,seconds,share.
// --substeps and --steps-per-frame override the library's default solver settings (to explore).
// Scenes are built as ModelSpec here, with the library's default solver settings.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "bake/sim/model.hpp"

namespace {

using np::sim::ModelSpec;

ModelSpec base(const char* name, int count, int masses, double duration_s) {
  ModelSpec s;
  s.name = name;
  s.seed = 7;
  s.fps = 28.0;
  s.duration_s = duration_s;
  s.noodles.count = count;
  s.noodles.masses_per_noodle = masses;
  np::sim::ToolSpec a;  // two chopsticks moving untidily (seeded random walks)
  a.path = np::sim::PathKind::kRandomWalk;
  a.center_x_m = -0.02;
  np::sim::ToolSpec b = a;
  b.center_x_m = 0.02;
  b.speed_m_s = 0.12;
  s.tools = {a, b};
  return s;
}

struct Scene {
  const char* name;
  ModelSpec spec;
};

std::vector<Scene> scenes(bool quick) {
  const double d = quick ? 2.0 : 10.0;
  std::vector<Scene> out;
  out.push_back({"paper", base("paper", 50, 6, d)});  // thesis: 50 x 6, 32.5 cm pan, 6.4 cm wall
  out.push_back({"200x24", base("200x24", 200, 24, d)});
  ModelSpec big = base("1000x40", 1000, 40, quick ? 1.0 : d);
  out.push_back({"1000x40", big});
  ModelSpec still = base("200x24-still", 200, 24, d);  // no chopsticks: the pile lands and lies
  still.tools.clear();
  out.push_back({"200x24-still", still});
  ModelSpec serving = base("serving", 450, 25, quick ? 2.0 : 8.0);
  serving.pan.radius_m = 0.1625;
  serving.noodles.length_m = 0.25;
  serving.noodles.mass_kg = 0.00089;
  serving.solver.iterations = 2;
  out.push_back({"serving", serving});
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  bool phases = false;
  int substeps = 0;
  int steps_per_frame = 0;
  int rest = -1;  // -1: the library's default
  std::string filter;
  std::vector<int> thread_counts = {1, 2};
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0) quick = true;
    else if (std::strcmp(argv[i], "--phases") == 0) phases = true;
    else if (std::strcmp(argv[i], "--substeps") == 0 && i + 1 < argc) substeps = std::atoi(argv[++i]);
    else if (std::strcmp(argv[i], "--rest") == 0 && i + 1 < argc) rest = std::strcmp(argv[++i], "off") == 0 ? 0 : 1;
    else if (std::strcmp(argv[i], "--steps-per-frame") == 0 && i + 1 < argc) steps_per_frame = std::atoi(argv[++i]);
    else if (std::strcmp(argv[i], "--help") == 0) {
      std::printf(
          "usage: bench_sim [--quick] [--threads N] [--phases] [--rest on|off] [--substeps N] "
          "[--steps-per-frame N] [SCENE_FILTER]\n");
      return 0;
    } else if (std::strcmp(argv[i], "--threads") == 0 && i + 1 < argc) thread_counts = {std::atoi(argv[++i])};
    else filter = argv[i];
  }
  std::printf("scene,threads,rest,masses,steps,wall_s,ns_per_mass_step,awake_share,interpenetrations,hash\n");
  for (Scene& sc : scenes(quick)) {
    if (!filter.empty() && std::string(sc.name).find(filter) == std::string::npos) continue;
    if (substeps > 0) sc.spec.solver.substeps = substeps;
    if (rest >= 0) sc.spec.solver.rest = rest == 1;
    if (steps_per_frame > 0) sc.spec.solver.dt_s = 1.0 / (sc.spec.fps * steps_per_frame);
    auto model = np::sim::compile_model(sc.spec);
    const int per_frame = np::sim::steps_per_frame(*model);
    const auto frames = static_cast<long>(sc.spec.duration_s * sc.spec.fps + 0.5);
    for (int threads : thread_counts) {
      np::sim::State state = np::sim::initial_state(*model);
      np::sim::Scratch scratch(*model, threads);
      np::sim::Stats stats;
      np::sim::set_profiling(scratch, phases);
      int worst = 0;
      double resting = 0.0;
      const auto t0 = std::chrono::steady_clock::now();
      for (long f = 0; f < frames; ++f) {
        for (int k = 0; k < per_frame; ++k) {
          np::sim::step(*model, state, scratch, stats,
                        k + 1 == per_frame ? np::sim::StatsDetail::kAll : np::sim::StatsDetail::kCheap);
          resting += stats.resting_masses;
        }
        worst = std::max(worst, static_cast<int>(stats.interpenetrations));
        if (!stats.finite) break;
      }
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const long steps = static_cast<long>(state.step);
      const int P = np::sim::mass_count(*model);
      const double awake = 1.0 - resting / (double(P) * double(std::max(steps, 1L)));
      std::printf("%s,%d,%s,%d,%ld,%.4f,%.2f,%.3f,%d,%016llx\n", sc.name, threads, sc.spec.solver.rest ? "on" : "off",
                  P, steps, wall, wall * 1e9 / (double(P) * double(std::max(steps, 1L))), awake, worst,
                  static_cast<unsigned long long>(np::sim::state_hash(state)));
      std::fflush(stdout);
      if (phases) {
        const np::sim::PhaseTimes pt = np::sim::phase_times(scratch);
        for (int k = 0; k < np::sim::PhaseTimes::kCount; ++k)
          std::fprintf(stderr, "phase,%s,%d,%s,%.4f,%.3f\n", sc.name, threads, np::sim::PhaseTimes::kNames[k],
                       pt.seconds[k], pt.seconds[k] / wall);
        std::fprintf(stderr, "phase,%s,%d,broad_queries_per_substep,%.3f,\n", sc.name, threads,
                     double(pt.broad_queries) / double(std::max<std::int64_t>(pt.substeps, 1)));
        std::fprintf(stderr, "phase,%s,%d,refreshed_share_per_query,%.4f,\n", sc.name, threads,
                     double(pt.refreshed) / (double(std::max<std::int64_t>(pt.broad_queries, 1)) *
                                             double(np::sim::mass_count(*model) - static_cast<int>(sc.spec.noodles.count))));
        const double steps = double(std::max<std::int64_t>(pt.steps, 1));
        std::fprintf(stderr, "phase,%s,%d,pairs_per_step,%.0f,\nphase,%s,%d,contacts_per_step,%.0f,\n", sc.name,
                     threads, double(pt.pairs) / steps, sc.name, threads, double(pt.contacts) / steps);
        std::fprintf(stderr, "phase,%s,%d,active_contacts_per_substep,%.0f,\n", sc.name, threads,
                     double(pt.active) / double(std::max<std::int64_t>(pt.substeps, 1)));
        std::fprintf(stderr, "phase,%s,%d,extra_passes,%lld,\n", sc.name, threads, static_cast<long long>(pt.extra_passes));
      }
    }
  }
  return 0;
}
