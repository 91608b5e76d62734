#include "atlas/manifest_io.hpp"

#include <cmath>
#include <fstream>
#include <system_error>

#include "atlas/bounded_file.hpp"
#include "atlas/json_reader.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace np::atlas {
namespace {

// The remedy for an atlas.json that a check refuses: the file is written by bake, not by hand.
constexpr const char* kRebakeFix = "rebake the atlas with 'bake render'";

/// The atlas reader's JsonReader: a missing key means the atlas was not written by 'bake render'.
class Reader : public JsonReader {
 public:
  Reader(const json& j, std::string path, const std::string& file, Diagnostics& diag)
      : JsonReader(j, std::move(path), file, diag, kRebakeFix) {}
};

void read_pages(const json* arr, const std::string& file, Manifest& m, Diagnostics& diag) {
  if (arr == nullptr) return;
  if (!arr->is_array()) {
    diag.add(Diagnostic{file, 0, 0, "pages", "expected an array", ""});
    return;
  }
  if (arr->size() > static_cast<std::size_t>(kMaxPages)) {
    diag.add(Diagnostic{file, 0, 0, "pages", std::to_string(arr->size()) + " pages exceed the limit of " +
                                                 std::to_string(kMaxPages), ""});
    return;
  }
  for (std::size_t i = 0; i < arr->size(); ++i) {
    Reader r((*arr)[i], "pages[" + std::to_string(i) + "]", file, diag);
    Page p;
    p.color = r.string("color");
    p.normal = r.string("normal");
    p.height = r.string("height");
    p.first_frame = static_cast<int>(r.integer("first_frame", 0, kMaxFrames));
    p.cols = static_cast<int>(r.integer("cols", 1, kMaxPagePx));
    p.rows = static_cast<int>(r.integer("rows", 1, kMaxPagePx));
    m.pages.push_back(std::move(p));
  }
}

void read_centroids(const json* arr, const std::string& file, Manifest& m, Diagnostics& diag) {
  if (arr == nullptr) return;
  if (!arr->is_array() || arr->size() > static_cast<std::size_t>(kMaxFrames)) {
    diag.add(Diagnostic{file, 0, 0, "centroid_uv", "expected an array of [u, v] pairs, one per frame", ""});
    return;
  }
  m.centroid_uv.reserve(arr->size());
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const json& e = (*arr)[i];
    if (!e.is_array() || e.size() != 2 || !e[0].is_number() || !e[1].is_number()) {
      diag.add(Diagnostic{file, 0, 0, "centroid_uv[" + std::to_string(i) + "]", "expected [u, v]", ""});
      return;
    }
    m.centroid_uv.push_back({e[0].get<double>(), e[1].get<double>()});
  }
}

void read_loop(const json* loop, const std::string& file, Manifest& m, Diagnostics& diag) {
  if (loop == nullptr) return;
  Reader r(*loop, "loop", file, diag);
  m.loop_mode = r.string("mode");
  const json* arr = r.get("transitions");
  if (arr == nullptr) return;
  if (!arr->is_array()) {
    r.report("transitions", "expected an array of [from, to, cost]", "");
    return;
  }
  // Bounded before reading, so a huge list costs no second copy (frame_count is read first).
  const auto max_transitions = static_cast<std::size_t>(kMaxTransitionsPerFrame) * static_cast<std::size_t>(m.frame_count);
  if (arr->size() > max_transitions) {
    r.report("transitions",
             std::to_string(arr->size()) + " transitions exceed the limit of " +
                 std::to_string(kMaxTransitionsPerFrame) + " per frame",
             kRebakeFix);
    return;
  }
  m.transitions.reserve(arr->size());
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const json& e = (*arr)[i];
    if (!e.is_array() || e.size() != 3 || !e[0].is_number_integer() || !e[1].is_number_integer() ||
        !e[2].is_number()) {
      diag.add(Diagnostic{file, 0, 0, "loop.transitions[" + std::to_string(i) + "]",
                          "expected [from, to, cost] with integer frames", ""});
      return;
    }
    const long long from = e[0].get<long long>();
    const long long to = e[1].get<long long>();
    if (from < 0 || to < 0 || from > kMaxFrames || to > kMaxFrames) {
      diag.add(Diagnostic{file, 0, 0, "loop.transitions[" + std::to_string(i) + "]", "frame index out of range", ""});
      return;
    }
    m.transitions.push_back({static_cast<int>(from), static_cast<int>(to), e[2].get<double>()});
  }
}

void check_name(const std::string& name, const std::string& key, const std::string& file, Diagnostics& diag) {
  if (!is_safe_file_name(name)) {
    diag.add(Diagnostic{file, 0, 0, key, "page file '" + echo(name) + "' is not a plain file name inside the atlas directory",
                        "page files must be names like 'color-000.png', without '/' or '..'"});
  }
}

bool finite_positive(double x) { return std::isfinite(x) && x > 0.0; }

}  // namespace

bool is_safe_file_name(const std::string& name) {
  if (name.empty() || name == "." || name == "..") return false;
  for (const char c : name) {
    if (c == '/' || c == '\\' || static_cast<unsigned char>(c) < 0x20) return false;
  }
  return true;
}

fs::path atlas_dir_of(const fs::path& path) {
  std::error_code ec;
  if (path.filename() == kManifestFile && fs::is_regular_file(path, ec)) return path.parent_path();
  return path;
}

PageSize page_size(const Manifest& m, const Page& p) {
  return {p.cols * m.frame_width_px, p.rows * m.frame_height_px};
}

FrameRect frame_rect(const Manifest& m, int frame) {
  // Pages tile frames contiguously (validate checks), so a search over first_frame suffices.
  int page = 0;
  for (int i = 0; i < static_cast<int>(m.pages.size()); ++i) {
    if (m.pages[i].first_frame <= frame) page = i;
  }
  const Page& p = m.pages[page];
  const int k = frame - p.first_frame;
  return {page, (k % p.cols) * m.frame_width_px, (k / p.cols) * m.frame_height_px, m.frame_width_px,
          m.frame_height_px};
}

void line_column_of(const std::string& text, std::size_t offset, int& line, int& column) {
  line = 1;
  column = 1;
  for (std::size_t i = 0; i < text.size() && i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
}

json to_json(const Manifest& m) {
  json pages = json::array();
  for (const Page& p : m.pages) {
    pages.push_back(json{{"color", p.color}, {"normal", p.normal}, {"height", p.height},
                         {"first_frame", p.first_frame}, {"cols", p.cols}, {"rows", p.rows}});
  }
  json centroids = json::array();
  for (const auto& c : m.centroid_uv) centroids.push_back(json::array({c[0], c[1]}));
  json transitions = json::array();
  for (const Transition& t : m.transitions) transitions.push_back(json::array({t.from, t.to, t.cost}));
  json j = json::object();
  j["format"] = m.format;
  j["version"] = m.version;
  j["frame"] = json{{"width_px", m.frame_width_px}, {"height_px", m.frame_height_px},
                    {"extent_m", m.extent_m}, {"height_scale_m", m.height_scale_m}};
  j["fps"] = m.fps;
  j["frame_count"] = m.frame_count;
  j["pages"] = std::move(pages);
  j["centroid_uv"] = std::move(centroids);
  j["loop"] = json{{"mode", m.loop_mode}, {"transitions", std::move(transitions)}};
  j["source"] = json{{"clip", m.source_clip}, {"sha256", m.source_sha256}};
  return j;
}

Manifest from_json(const json& j, const std::string& file, Diagnostics& diag) {
  Manifest m;
  const std::size_t before = diag.size();
  Reader root(j, "", file, diag);
  if (!j.is_object()) return m;
  m.format = root.string("format");
  if (m.format != kFormat) {
    root.report("format", "'" + echo(m.format) + "' is not a noodlepan atlas (expected '" + kFormat + "')",
                "point at a directory written by 'bake render'");
    return m;
  }
  m.version = static_cast<int>(root.integer("version", 0, 1'000'000));
  if (m.version != kFormatVersion) {
    root.report("version", "atlas format version " + std::to_string(m.version) + " is not supported (this reader knows " +
                               std::to_string(kFormatVersion) + ")", "rebake the atlas with this version of 'bake render'");
    return m;
  }
  if (const json* f = root.get("frame")) {
    Reader fr(*f, "frame", file, diag);
    m.frame_width_px = static_cast<int>(fr.integer("width_px", 1, kMaxPagePx));
    m.frame_height_px = static_cast<int>(fr.integer("height_px", 1, kMaxPagePx));
    m.extent_m = fr.number("extent_m");
    m.height_scale_m = fr.number("height_scale_m");
  }
  m.fps = root.number("fps");
  m.frame_count = static_cast<int>(root.integer("frame_count", 1, kMaxFrames));
  read_pages(root.get("pages"), file, m, diag);
  read_centroids(root.get("centroid_uv"), file, m, diag);
  read_loop(root.get("loop"), file, m, diag);
  if (const json* s = root.get("source")) {
    Reader sr(*s, "source", file, diag);
    m.source_clip = sr.string("clip");
    m.source_sha256 = sr.string("sha256");
  }
  if (diag.size() == before) validate(m, file, diag);
  return m;
}

void validate(const Manifest& m, const std::string& file, Diagnostics& diag) {
  auto bad = [&](const std::string& key, const std::string& msg, const std::string& fix = "") {
    diag.add(Diagnostic{file, 0, 0, key, msg, fix});
  };
  if (m.format != kFormat) bad("format", "expected '" + std::string(kFormat) + "'");
  if (m.version != kFormatVersion) bad("version", "expected " + std::to_string(kFormatVersion));
  if (m.frame_width_px < 1 || m.frame_width_px > kMaxPagePx || m.frame_height_px < 1 || m.frame_height_px > kMaxPagePx) {
    bad("frame", "frame size " + std::to_string(m.frame_width_px) + "x" + std::to_string(m.frame_height_px) +
                     " px is outside 1.." + std::to_string(kMaxPagePx));
    return;
  }
  if (!finite_positive(m.extent_m)) bad("frame.extent_m", "must be a positive number of metres");
  if (!finite_positive(m.height_scale_m)) bad("frame.height_scale_m", "must be a positive number of metres per unit");
  if (!finite_positive(m.fps)) bad("fps", "must be a positive number");
  if (m.frame_count < 1 || m.frame_count > kMaxFrames) {
    bad("frame_count", std::to_string(m.frame_count) + " is outside 1.." + std::to_string(kMaxFrames));
    return;
  }
  if (m.pages.empty()) bad("pages", "no pages");
  if (m.pages.size() > static_cast<std::size_t>(kMaxPages)) bad("pages", "more than " + std::to_string(kMaxPages) + " pages");
  long long next = 0;  // the frame the next page must start with
  for (std::size_t i = 0; i < m.pages.size(); ++i) {
    const Page& p = m.pages[i];
    const std::string key = "pages[" + std::to_string(i) + "]";
    check_name(p.color, key + ".color", file, diag);
    check_name(p.normal, key + ".normal", file, diag);
    check_name(p.height, key + ".height", file, diag);
    if (p.cols < 1 || p.rows < 1) {
      bad(key, "cols and rows must be at least 1");
      return;
    }
    const long long w = static_cast<long long>(p.cols) * m.frame_width_px;
    const long long h = static_cast<long long>(p.rows) * m.frame_height_px;
    if (w > kMaxPagePx || h > kMaxPagePx) {
      bad(key, "page of " + std::to_string(w) + "x" + std::to_string(h) + " px exceeds " + std::to_string(kMaxPagePx) +
                   " px per side");
    }
    if (p.first_frame != next) {
      bad(key + ".first_frame", std::to_string(p.first_frame) + " does not follow the previous page (expected " +
                                    std::to_string(next) + ")");
      return;
    }
    const long long capacity = static_cast<long long>(p.cols) * p.rows;
    const bool last = i + 1 == m.pages.size();
    if (!last && next + capacity > m.frame_count) {
      bad(key, "page holds frames beyond frame_count " + std::to_string(m.frame_count) + " but is not the last page");
      return;
    }
    if (last && (next + capacity < m.frame_count || next + capacity - p.cols >= m.frame_count)) {
      bad("frame_count", std::to_string(m.frame_count) + " frames do not match the pages, whose last page ends at frame " +
                             std::to_string(next + capacity) + " with rows of " + std::to_string(p.cols));
      return;
    }
    next += capacity;
  }
  if (m.centroid_uv.size() != static_cast<std::size_t>(m.frame_count)) {
    bad("centroid_uv", std::to_string(m.centroid_uv.size()) + " centroids for " + std::to_string(m.frame_count) + " frames");
  }
  for (std::size_t i = 0; i < m.centroid_uv.size(); ++i) {
    if (!std::isfinite(m.centroid_uv[i][0]) || !std::isfinite(m.centroid_uv[i][1])) {
      bad("centroid_uv[" + std::to_string(i) + "]", "not finite");
      break;
    }
  }
  if (m.loop_mode != "pingpong") bad("loop.mode", "'" + echo(m.loop_mode) + "' is not a known loop mode (expected 'pingpong')");
  if (m.transitions.size() > static_cast<std::size_t>(kMaxTransitionsPerFrame) * static_cast<std::size_t>(m.frame_count)) {
    bad("loop.transitions", "more than " + std::to_string(kMaxTransitionsPerFrame) + " transitions per frame");
  }
  for (std::size_t i = 0; i < m.transitions.size(); ++i) {
    const Transition& t = m.transitions[i];
    if (t.from < 0 || t.from >= m.frame_count || t.to < 0 || t.to >= m.frame_count || !std::isfinite(t.cost) ||
        t.cost < 0.0) {
      bad("loop.transitions[" + std::to_string(i) + "]", "frames must lie in 0.." + std::to_string(m.frame_count - 1) +
                                                             " and the cost must be finite and >= 0");
      break;
    }
  }
}

void validate_files(const Manifest& m, const fs::path& dir, const std::string& file, Diagnostics& diag) {
  for (std::size_t i = 0; i < m.pages.size(); ++i) {
    const Page& p = m.pages[i];
    const std::pair<const char*, const std::string*> names[] = {{"color", &p.color}, {"normal", &p.normal}, {"height", &p.height}};
    for (const auto& [what, name] : names) {
      if (!is_safe_file_name(*name)) continue;  // validate() reported it
      std::error_code ec;
      if (!fs::is_regular_file(dir / *name, ec)) {
        diag.add(Diagnostic{file, 0, 0, "pages[" + std::to_string(i) + "]." + what,
                            "page file '" + (dir / *name).string() + "' is missing",
                            "the atlas is incomplete: rebake it with 'bake render'"});
      }
    }
  }
}

std::optional<Manifest> read_manifest(const fs::path& path, Diagnostics& diag) {
  const fs::path dir = atlas_dir_of(path);
  const fs::path file_path = dir / kManifestFile;
  const std::string file = file_path.string();
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    diag.add(Diagnostic{dir.string(), 0, 0, "", "is not an atlas directory (it does not exist or is not a directory)",
                        "pass the directory 'bake render -o' wrote"});
    return std::nullopt;
  }
  const std::optional<std::string> text =
      read_bounded(file_path, kMaxManifestBytes, "the manifest", "pass a directory written by 'bake render', which ends with atlas.json", diag);
  if (!text) return std::nullopt;
  const std::optional<json> j = parse_json(*text, file, kRebakeFix, diag);
  if (!j) return std::nullopt;
  const std::size_t before = diag.size();
  Manifest m = from_json(*j, file, diag);
  if (diag.size() == before) validate_files(m, dir, file, diag);
  diag.default_fix(before, kRebakeFix);
  if (diag.size() != before) return std::nullopt;
  return m;
}

Manifest load_manifest(const fs::path& dir) {
  Diagnostics diag;
  std::optional<Manifest> m = read_manifest(dir, diag);
  if (!m) throw first_problem(diag, ExitCode::kBadInput);
  return *std::move(m);
}

void write_manifest(const Manifest& m, const fs::path& dir) {
  const fs::path file_path = dir / kManifestFile;
  Diagnostics diag;
  validate(m, file_path.string(), diag);
  if (!diag.empty()) throw UserError(ExitCode::kRuntime, "internal error: refusing to write an invalid manifest: " + format(diag.items().front()));
  std::ofstream out(file_path, std::ios::binary | std::ios::trunc);
  out << to_json(m).dump(1) << '\n';
  out.flush();
  if (!out) fail_io(file_path.string(), "cannot write the manifest", "check free space and permissions");
}

}  // namespace np::atlas
