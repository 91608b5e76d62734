// bench_bad_inputs: what each input of the bad-input corpus (tests/bad-inputs/, plus the
// generated ones) costs the program that refuses it: wall time and peak resident memory of the
// whole process, start-up included. Prints CSV:
//   input,program,exit,wall_s,peak_rss_mib
// then a `worst` row per column (the slowest input's time, the hungriest input's memory).
// Usage: bench_bad_inputs   (runs this build's bake and player)

#include <cstdio>
#include <string>

#include "tests/e2e/bad_inputs.hpp"
#include "tests/support/temp_dir.hpp"

int main() {
  np::test::TempDir work("bench-bad-inputs");
  const std::vector<np::test::BadInput> cases = np::test::bad_input_cases(work.path());
  std::printf("input,program,exit,wall_s,peak_rss_mib\n");
  double worst_s = 0.0, worst_mib = 0.0;
  std::string slowest, hungriest;
  for (const np::test::BadInput& c : cases) {
    const np::test::CommandResult r = np::test::run_bad_input(c);
    const double mib = static_cast<double>(r.peak_rss_kib) / 1024.0;
    std::printf("%s,%s,%d,%.3f,%.1f\n", c.name.c_str(), c.program.c_str(), r.exit_code, r.wall_s, mib);
    if (r.wall_s > worst_s) {
      worst_s = r.wall_s;
      slowest = c.name;
    }
    if (mib > worst_mib) {
      worst_mib = mib;
      hungriest = c.name;
    }
  }
  std::printf("worst time: %s,,,%.3f,\n", slowest.c_str(), worst_s);
  std::printf("worst memory: %s,,,,%.1f\n", hungriest.c_str(), worst_mib);
  return 0;
}
