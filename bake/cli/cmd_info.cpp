// `bake info clip.h5|ATLASDIR|SETDIR [--json]`: a human summary of a clip, an atlas or a set; JSON for machines.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "atlas/diagnostics.hpp"
#include "atlas/manifest_io.hpp"
#include "bake/cli/command.hpp"
#include "bake/cli/info_set.hpp"
#include "bake/clip/clip_io.hpp"

namespace np::bake {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::uintmax_t size_or_zero(const fs::path& p) {
  std::error_code ec;
  const auto n = fs::file_size(p, ec);
  return ec ? 0 : n;
}

json clip_summary(const std::string& path) {
  const clip::Clip c = clip::read_clip(path);
  const int frames = c.frame_count();
  float dmin = 0.0f, dmax = 0.0f;
  if (!c.diameter_m.empty()) {
    const auto [lo, hi] = std::minmax_element(c.diameter_m.begin(), c.diameter_m.end());
    dmin = *lo;
    dmax = *hi;
  }
  double ke_max = 0.0, strain_max = 0.0;
  long long interpen = 0;
  for (double e : c.stats.kinetic_energy) ke_max = std::max(ke_max, e);
  for (float s : c.stats.max_strain) strain_max = std::max(strain_max, static_cast<double>(s));
  for (auto n : c.stats.interpenetrations) interpen += n;
  double drift = 0.0;  // largest centroid distance from the pan centre, m
  for (std::size_t k = 0; k + 2 < c.centroid.size(); k += 3) {
    drift = std::max(drift, std::hypot(static_cast<double>(c.centroid[k]), static_cast<double>(c.centroid[k + 1])));
  }
  return json{{"kind", "clip"},
              {"path", path},
              {"bytes", size_or_zero(path)},
              {"generator", c.generator},
              {"seed", c.seed},
              {"frames", frames},
              {"fps", c.fps},
              {"duration_s", frames > 0 ? c.time_s.back() - c.time_s.front() : 0.0},
              {"strands", c.strand_count()},
              {"masses", c.mass_count()},
              {"tools", c.tool_count()},
              {"pan_radius_m", c.pan_radius_m},
              {"wall_height_m", c.wall_height_m},
              {"diameter_m", {dmin, dmax}},
              {"max_kinetic_energy_j", ke_max},
              {"max_strain", strain_max},
              {"interpenetrations", interpen},
              {"max_centroid_offset_m", drift}};
}

json atlas_summary(const fs::path& dir_or_file) {
  const fs::path dir = atlas::atlas_dir_of(dir_or_file);
  const atlas::Manifest m = atlas::load_manifest(dir);
  std::uintmax_t bytes = size_or_zero(dir / atlas::kManifestFile);
  json pages = json::array();
  for (const atlas::Page& p : m.pages) {
    const auto size = atlas::page_size(m, p);
    bytes += size_or_zero(dir / p.color) + size_or_zero(dir / p.normal) + size_or_zero(dir / p.height);
    pages.push_back(json{{"color", p.color}, {"first_frame", p.first_frame}, {"cols", p.cols}, {"rows", p.rows},
                         {"width_px", size.width_px}, {"height_px", size.height_px}});
  }
  double cmin = 0.0, cmax = 0.0;
  if (!m.transitions.empty()) {
    cmin = cmax = m.transitions.front().cost;
    for (const auto& t : m.transitions) {
      cmin = std::min(cmin, t.cost);
      cmax = std::max(cmax, t.cost);
    }
  }
  return json{{"kind", "atlas"},
              {"path", dir.string()},
              {"bytes", bytes},
              {"format", m.format},
              {"version", m.version},
              {"frames", m.frame_count},
              {"fps", m.fps},
              {"duration_s", m.frame_count / m.fps},
              {"frame_px", {m.frame_width_px, m.frame_height_px}},
              {"extent_m", m.extent_m},
              {"height_scale_m", m.height_scale_m},
              {"pages", pages},
              {"loop_mode", m.loop_mode},
              {"transitions", m.transitions.size()},
              {"transition_cost", {cmin, cmax}},
              {"source_clip", m.source_clip},
              {"source_sha256", m.source_sha256}};
}

/// A JSON number as text with at most 4 significant digits; other values as JSON.
std::string num(const json& v) {
  if (v.is_number_float()) {
    std::ostringstream os;
    os << std::setprecision(4) << v.get<double>();
    return os.str();
  }
  return v.dump();
}

std::string mb(std::uintmax_t bytes) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(2) << bytes / 1e6 << " MB";
  return os.str();
}

void print_human(const json& j, std::ostream& os) {
  if (j["kind"] == "clip") {
    os << j["path"].get<std::string>() << ": noodlepan clip, " << mb(j["bytes"]) << '\n'
       << "  frames      " << num(j["frames"]) << " at " << num(j["fps"]) << " fps (" << num(j["duration_s"]) << " s)\n"
       << "  noodles     " << num(j["strands"]) << " strands, " << num(j["masses"]) << " masses, diameter "
       << num(j["diameter_m"][0]) << ".." << num(j["diameter_m"][1]) << " m\n"
       << "  pan         radius " << num(j["pan_radius_m"]) << " m, wall " << num(j["wall_height_m"]) << " m, "
       << num(j["tools"]) << " tool(s)\n"
       << "  stats       max kinetic energy " << num(j["max_kinetic_energy_j"]) << " J, max strain " << num(j["max_strain"])
       << ", interpenetrations " << num(j["interpenetrations"]) << '\n'
       << "  centroid    up to " << num(j["max_centroid_offset_m"]) << " m from the pan centre\n"
       << "  made by     " << j["generator"].get<std::string>() << ", seed " << num(j["seed"]) << '\n';
    return;
  }
  os << j["path"].get<std::string>() << ": noodlepan atlas v" << num(j["version"]) << ", " << mb(j["bytes"]) << '\n'
     << "  frames      " << num(j["frames"]) << " of " << num(j["frame_px"][0]) << "x" << num(j["frame_px"][1]) << " px at "
     << num(j["fps"]) << " fps (" << num(j["duration_s"]) << " s), covering " << num(j["extent_m"]) << " m\n"
     << "  pages       " << j["pages"].size() << ':';
  for (const auto& p : j["pages"]) {
    os << ' ' << num(p["width_px"]) << 'x' << num(p["height_px"]);
  }
  os << '\n'
     << "  loop        " << j["loop_mode"].get<std::string>() << ", " << num(j["transitions"]) << " transitions";
  if (j["transitions"].get<std::size_t>() > 0) {
    os << " (cost " << num(j["transition_cost"][0]) << ".." << num(j["transition_cost"][1]) << " diameters)";
  }
  os << '\n'
     << "  source      " << j["source_clip"].get<std::string>() << " sha256 " << j["source_sha256"].get<std::string>()
     << '\n';
}

}  // namespace

void add_info_command(CLI::App& app, CommonOptions& common, CommandTable& table) {
  struct Args {
    std::string path;
    bool json = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand("info", "Summarise a clip (clip.h5), an atlas directory or a clip set (its directory or set.json)");
  sub->add_option("path", args->path, "A clip.h5 file, an atlas directory (or its atlas.json), or a set directory (or its set.json)")->required();
  sub->add_flag("--json", args->json, "Print one JSON object instead of the human summary");
  add_common_options(*sub, common);
  table[sub] = [args] {
    std::error_code ec;
    const fs::path p = args->path;
    if (!fs::exists(p, ec)) {
      fail_input(args->path, "", "does not exist", "pass a clip.h5 file, an atlas directory or a set directory");
    }
    const bool is_set = is_set_path(p);
    const bool is_atlas = !is_set && (fs::is_directory(p, ec) || p.filename() == atlas::kManifestFile);
    const json j = is_set ? set_summary(p) : is_atlas ? atlas_summary(p) : clip_summary(args->path);
    if (args->json) {
      std::cout << j.dump(2) << '\n';
    } else if (is_set) {
      print_set_summary(j, std::cout);
    } else {
      print_human(j, std::cout);
    }
    return to_int(ExitCode::kOk);
  };
}

}  // namespace np::bake
