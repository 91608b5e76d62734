#include <catch2/catch.hpp>

#include <atomic>
#include <cstdint>
#include <vector>

#include "bake/sim/thread_pool.hpp"

using np::sim::ThreadPool;

TEST_CASE("run_chunks visits every index once, in the chunks its index names", "[thread_pool]") {
  for (int threads : {1, 2, 4}) {
    ThreadPool pool(threads);
    for (std::int64_t n : {1, 255, 256, 5000, 100001}) {
      const std::int64_t size = 97;
      const std::int64_t chunks = (n + size - 1) / size;
      std::vector<int> seen(static_cast<std::size_t>(n), 0);
      std::vector<std::int64_t> first(static_cast<std::size_t>(chunks), -1), last(first);
      std::vector<std::atomic<int>> by_worker(static_cast<std::size_t>(threads));
      pool.run_chunks(n, size, [&](int worker, std::int64_t c, std::int64_t b, std::int64_t e) {
        first[static_cast<std::size_t>(c)] = b;
        last[static_cast<std::size_t>(c)] = e;
        by_worker[static_cast<std::size_t>(worker)].fetch_add(1);
        for (auto i = b; i < e; ++i) ++seen[static_cast<std::size_t>(i)];
      });
      INFO(threads << " threads, n = " << n);
      for (int s : seen) REQUIRE(s == 1);
      for (std::int64_t c = 0; c < chunks; ++c) {
        REQUIRE(first[static_cast<std::size_t>(c)] == c * size);
        REQUIRE(last[static_cast<std::size_t>(c)] == std::min(n, (c + 1) * size));
      }
      int total = 0;
      for (auto& k : by_worker) total += k.load();
      CHECK(total == chunks);
    }
  }
}
