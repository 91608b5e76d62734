// Cross-clip transition search (bake/render/set_transitions.hpp) on synthetic clips the size of
// a shipped set: prints CSV (clips, frames, masses, threads, features_s, search_s, transitions).
//   bench_set_transitions [clips=5] [frames=200] [masses=11000] [threads=2]
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "bake/render/set_transitions.hpp"
#include "tests/bake/render/clip_fixtures.hpp"

int main(int argc, char** argv) {
  const int clips = argc > 1 ? std::atoi(argv[1]) : 5;
  const int frames = argc > 2 ? std::atoi(argv[2]) : 200;
  const int masses = argc > 3 ? std::atoi(argv[3]) : 11000;
  const int threads = argc > 4 ? std::atoi(argv[4]) : 2;
  const int per_strand = 11;
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  std::vector<np::render::SetClipFeatures> f;
  for (int c = 0; c < clips; ++c) {
    // Different periods make the clips differ; a shared period would make them all twins.
    const np::clip::Clip clip = np::test::make_stirred_clip(masses / per_strand, per_strand, frames, 40 + 7 * c);
    f.push_back(np::render::set_clip_features(clip, 0, frames));
  }
  const auto t1 = Clock::now();
  np::render::SetTransitionOptions o;
  o.max_cost = 1e9;  // keep every source frame's best targets: the most work the selection does
  const auto t = np::render::find_set_transitions(f, o, threads);
  const auto t2 = Clock::now();
  std::printf("clips,frames,masses,threads,features_s,search_s,transitions\n%d,%d,%d,%d,%.3f,%.3f,%zu\n", clips, frames,
              (masses / per_strand) * per_strand, threads, std::chrono::duration<double>(t1 - t0).count(),
              std::chrono::duration<double>(t2 - t1).count(), t.size());
  return 0;
}
