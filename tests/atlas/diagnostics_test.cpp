#include <catch2/catch.hpp>

#include "atlas/diagnostics.hpp"

TEST_CASE("a diagnostic formats as one line naming file, place, key and fix", "[diagnostics]") {
  const np::Diagnostic d{"scene.yaml", 12, 5, "noodles.mass_kg", "value -1 is out of range", "use a value > 0"};
  CHECK(np::format(d) == "scene.yaml:12:5: error: noodles.mass_kg: value -1 is out of range (fix: use a value > 0)");
}

TEST_CASE("a diagnostic without a place or fix omits them", "[diagnostics]") {
  CHECK(np::format({"clip.h5", 0, 0, "", "not an HDF5 file", ""}) == "clip.h5: error: not an HDF5 file");
  CHECK(np::format({"", 0, 0, "--frames", "must be positive", ""}) == "error: --frames: must be positive");
}

TEST_CASE("newlines in user text never split a diagnostic", "[diagnostics]") {
  const std::string line = np::format({"a.yaml", 1, 1, "k", "bad\nvalue", "x\ry"});
  CHECK(line.find('\n') == std::string::npos);
  CHECK(line.find('\r') == std::string::npos);
}

TEST_CASE("control bytes from a binary input and a huge key stay out of a diagnostic", "[diagnostics]") {
  const std::string line =
      np::format({"a.yaml", 4, 2, std::string(5000, 'k'), std::string("escape: \x01\x1b[2J\x7f"), "x"});
  CHECK(line.find('\x01') == std::string::npos);
  CHECK(line.find('\x1b') == std::string::npos);
  CHECK(line.find('\x7f') == std::string::npos);
  CHECK(line.find("escape: ??[2J?") != std::string::npos);
  CHECK(line.size() < 200);
}

TEST_CASE("default_fix fills only the later problems that have no fix", "[diagnostics]") {
  np::Diagnostics diag;
  diag.add({"a", 0, 0, "", "early", ""});
  diag.add({"a", 0, 0, "", "late", ""});
  diag.add({"a", 0, 0, "", "own", "do this"});
  diag.default_fix(1, "rebake");
  CHECK(diag.items()[0].fix.empty());
  CHECK(diag.items()[1].fix == "rebake");
  CHECK(diag.items()[2].fix == "do this");
}

TEST_CASE("UserError carries its exit code", "[diagnostics]") {
  try {
    np::fail_io("out/clip.h5", "disk full", "free some space");
    FAIL("fail_io returned");
  } catch (const np::UserError& e) {
    CHECK(e.code() == np::ExitCode::kIo);
    CHECK(np::to_int(e.code()) == 3);
    CHECK(std::string(e.what()) == "out/clip.h5: error: disk full (fix: free some space)");
  }
}
