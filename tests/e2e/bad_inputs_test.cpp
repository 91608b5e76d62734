#include <catch2/catch.hpp>

#include <sstream>

#include "tests/e2e/bad_inputs.hpp"
#include "tests/support/temp_dir.hpp"

namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

}  // namespace

TEST_CASE("every file of the bad-input corpus is listed in expect.tsv", "[e2e][bad-inputs]") {
  CHECK(np::test::unlisted_bad_inputs() == std::vector<std::string>{});
}

// Each input ends in its exit code, with every stderr line naming the file, bounded in length and
// free of libraries' own lines, within the run's time limit and well under the memory a kiosk or
// build server can spare.
TEST_CASE("every bad input ends in its exit code and a line naming the file, in bounded memory", "[e2e][bad-inputs]") {
  np::test::TempDir work("bad-inputs");
  const std::vector<np::test::BadInput> cases = np::test::bad_input_cases(work.path());
  REQUIRE(cases.size() >= 40);
  for (const np::test::BadInput& c : cases) {
    const np::test::CommandResult r = np::test::run_bad_input(c);
    INFO(c.name << "\n" << r.err);
    CHECK(r.exit_code == c.exit_code);
    CHECK(r.peak_rss_kib < 512 * 1024);
    CHECK(r.out.size() < 4096);
    if (c.exit_code == 0) continue;
    CHECK(r.err.find(c.fragment) != std::string::npos);
    const std::vector<std::string> lines = lines_of(r.err);
    REQUIRE_FALSE(lines.empty());
    for (const std::string& line : lines) {
      CHECK(line.rfind(c.program + ": " + c.file.string(), 0) == 0);
      CHECK(line.size() <= 400);
      CHECK(line.find(" error: ") != std::string::npos);
      CHECK(line.find("(fix: ") != std::string::npos);
    }
  }
}
