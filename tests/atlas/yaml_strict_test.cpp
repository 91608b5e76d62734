#include <catch2/catch.hpp>

#include "atlas/yaml_strict.hpp"

using np::yaml::MapReader;
using np::yaml::Range;

namespace {
struct Loaded {
  np::Diagnostics diag;
  std::optional<np::yaml::Document> doc;
  explicit Loaded(const std::string& text) { doc = np::yaml::load_string(text, "t.yaml", diag); }
};
}  // namespace

TEST_CASE("numbers, defaults and nested maps read with their key paths", "[yaml]") {
  Loaded l("pan:\n  radius_m: 0.1625\n  floor: {friction: 0.4}\n");
  REQUIRE(l.doc);
  MapReader root(l.doc->root, "t.yaml", "", l.diag);
  MapReader pan = root.map("pan");
  CHECK(pan.number("radius_m", 1.0, Range::positive()) == Approx(0.1625));
  CHECK(pan.number("wall_height_m", 0.064, Range::positive()) == Approx(0.064));
  MapReader floor = pan.map("floor");
  CHECK(floor.number("friction", 0.0, Range::unit()) == Approx(0.4));
  floor.finish();
  pan.finish();
  root.finish();
  CHECK(l.diag.empty());
}

TEST_CASE("an unknown key is reported at its line and column with a suggestion", "[yaml]") {
  Loaded l("noodles:\n  count: 50\n  mass_gk: 0.001\n");
  REQUIRE(l.doc);
  MapReader root(l.doc->root, "t.yaml", "", l.diag);
  MapReader n = root.map("noodles");
  n.integer("count", 1, 1, 1000000);
  n.number("mass_kg", 0.001, Range::positive());
  n.finish();
  root.finish();
  REQUIRE(l.diag.size() == 1);
  const np::Diagnostic& d = l.diag.items()[0];
  CHECK(d.line == 3);
  CHECK(d.column == 3);
  CHECK(d.key == "noodles.mass_gk");
  CHECK(d.fix == "did you mean 'mass_kg'?");
}

TEST_CASE("wrong types and out-of-range values are reported at the value", "[yaml]") {
  Loaded l("a: -2\nb: hello\nc: 1.5\nd: [1, 2]\ne: stir\n");
  REQUIRE(l.doc);
  MapReader root(l.doc->root, "t.yaml", "", l.diag);
  CHECK(root.number("a", 7.0, Range::positive()) == 7.0);
  CHECK(root.number("b", 1.0) == 1.0);
  CHECK(root.integer("c", 3) == 3);
  CHECK(root.numbers("d", {}, 3).empty());
  CHECK(root.choice("e", "circle", {"circle", "figure8"}) == "circle");
  root.finish();
  REQUIRE(l.diag.size() == 5);
  CHECK(l.diag.items()[0].line == 1);
  CHECK(l.diag.items()[0].column == 4);
  CHECK(l.diag.items()[0].fix == "use a value > 0");
  CHECK(l.diag.items()[4].fix == "use one of: circle, figure8");
}

TEST_CASE("a YAML syntax error names its line", "[yaml]") {
  Loaded l("scene:\n  name: [unclosed\n");
  CHECK_FALSE(l.doc);
  REQUIRE(l.diag.size() == 1);
  CHECK(l.diag.items()[0].line >= 2);
  CHECK(l.diag.items()[0].message.find("YAML syntax error") == 0);
}

TEST_CASE("a missing required key is reported", "[yaml]") {
  Loaded l("x: 1\n");
  REQUIRE(l.doc);
  MapReader root(l.doc->root, "t.yaml", "", l.diag);
  root.number("x", 0.0);
  root.required_number("dt_s", Range::positive());
  REQUIRE(l.diag.size() == 1);
  CHECK(l.diag.items()[0].key == "dt_s");
  CHECK(l.diag.items()[0].message == "required key is missing");
}

TEST_CASE("edit distance", "[yaml]") {
  CHECK(np::yaml::edit_distance("mass_kg", "mass_gk") == 2);
  CHECK(np::yaml::edit_distance("", "abc") == 3);
  CHECK(np::yaml::edit_distance("same", "same") == 0);
}

TEST_CASE("a key written twice is an error at the second copy", "[yaml]") {
  Loaded l("fps: 28\nname: a\nfps: 30\n");
  REQUIRE(l.doc);
  MapReader root(l.doc->root, "t.yaml", "", l.diag);
  CHECK(root.number("fps", 1.0) == 28.0);
  root.string("name", "");
  root.finish();
  REQUIRE(l.diag.size() == 1);
  CHECK(l.diag.items()[0].line == 3);
  CHECK(l.diag.items()[0].message == "key written twice (first at line 1)");
}

namespace {

// The nine-level "billion laughs": each level lists the previous one ten times.
std::string alias_bomb() {
  std::string text = "a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n";
  for (int k = 1; k < 9; ++k) {
    const std::string p = "*a" + std::to_string(k - 1);
    text += "a" + std::to_string(k) + ": &a" + std::to_string(k) + " [" + p;
    for (int r = 1; r < 10; ++r) text += ", " + p;
    text += "]\n";
  }
  return text;
}

std::string first_line(const np::Diagnostics& d) { return d.empty() ? std::string() : format(d.items().front()); }

}  // namespace

TEST_CASE("a YAML alias is refused at its place before any tree is walked", "[yaml][bounds]") {
  Loaded l(alias_bomb());
  CHECK_FALSE(l.doc);
  REQUIRE(l.diag.size() == 1);
  CHECK(first_line(l.diag).find("t.yaml:2:") == 0);  // the first alias, on line 2
  CHECK(first_line(l.diag).find("aliases (*name) are not allowed") != std::string::npos);
}

TEST_CASE("nesting deeper than kMaxDepth is refused, block or flow", "[yaml][bounds]") {
  std::string block;
  for (int k = 0; k < 20000; ++k) block += std::string(static_cast<std::size_t>(k % 40), ' ') + "k:\n";
  // A block mapping 20,000 deep does not fit 1 MiB; this one nests 40 deep, then restarts.
  Loaded ok(block.substr(0, 40 * 60));
  CHECK(ok.diag.empty());
  std::string deep;
  for (int k = 0; k < 70; ++k) deep += std::string(static_cast<std::size_t>(k), ' ') + "k" + std::to_string(k) + ":\n";
  Loaded l(deep + std::string(70, ' ') + "v: 1\n");
  REQUIRE(l.diag.size() == 1);
  CHECK(first_line(l.diag).find("nested more than 64 levels deep") != std::string::npos);
  Loaded flow("a: " + std::string(100000, '[') + std::string(100000, ']') + "\n");
  REQUIRE(flow.diag.size() == 1);
  CHECK(first_line(flow.diag).find("t.yaml:1:") == 0);
  CHECK(first_line(flow.diag).find("nested more than 64") != std::string::npos);
}

TEST_CASE("an empty or comment-only file is an error naming it", "[yaml][bounds]") {
  for (const char* text : {"", "# only a comment\n\n", "---\n"}) {
    Loaded l(text);
    CHECK_FALSE(l.doc);
    REQUIRE(l.diag.size() == 1);
    CHECK(first_line(l.diag).find("t.yaml: ") == 0);
    CHECK(first_line(l.diag).find("empty (or holds only comments)") != std::string::npos);
  }
}

TEST_CASE("a second document is refused at its '---', not dropped", "[yaml][bounds]") {
  Loaded l("a: 1\n---\na: 2\n");
  CHECK_FALSE(l.doc);
  REQUIRE(l.diag.size() == 1);
  CHECK(first_line(l.diag).find("t.yaml:2:1: error: a second YAML document") == 0);
  Loaded one("---\na: 1\n...\n");  // one document, with its markers
  CHECK(one.doc);
  CHECK(one.diag.empty());
}

TEST_CASE("a long value is quoted cut short in its error", "[yaml][bounds]") {
  Loaded l("a: " + std::string(100000, '7') + "\n");
  REQUIRE(l.doc);
  np::yaml::MapReader r(l.doc->root, "t.yaml", "", l.diag);
  r.number("a", 1.0, np::yaml::Range::positive());
  REQUIRE(l.diag.size() == 1);
  CHECK(first_line(l.diag).size() < 200);
  CHECK(first_line(l.diag).find("got '7777777777777777777777777777777777777...'") != std::string::npos);
}

TEST_CASE("a file over 1 MiB, or not a regular file, is refused without reading it all", "[yaml][bounds]") {
  Loaded big("a: 1\n" + std::string(np::yaml::kMaxBytes, '#'));
  REQUIRE(big.diag.size() == 1);
  CHECK(first_line(big.diag).find("more than the 1048576 a settings file may be") != std::string::npos);
  np::Diagnostics diag;
  CHECK_FALSE(np::yaml::load_file("/dev/zero", diag));
  REQUIRE(diag.size() == 1);
  CHECK(first_line(diag) == "/dev/zero: error: is not a regular file (fix: check the path and its permissions)");
}
