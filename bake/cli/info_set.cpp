// `bake info SETDIR|set.json` (bake/cli/info_set.hpp).
#include "bake/cli/info_set.hpp"

#include <iomanip>
#include <map>
#include <ostream>
#include <sstream>
#include <system_error>

#include "atlas/set_manifest.hpp"

namespace np::bake {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

/// Bytes of a file, or of every file under a directory.
std::uintmax_t bytes_on_disk(const fs::path& p) {
  std::error_code ec;
  if (!fs::is_directory(p, ec)) {
    const auto n = fs::file_size(p, ec);
    return ec ? 0 : n;
  }
  std::uintmax_t total = 0;
  for (const auto& e : fs::recursive_directory_iterator(p, ec)) {
    if (e.is_regular_file(ec)) total += e.file_size(ec);
  }
  return total;
}

std::string motion_text(const atlas::MotionDescriptor& d) {
  std::ostringstream os;
  os << atlas::to_string(d.kind);
  if (d.axis != atlas::MotionAxis::kNone) os << ' ' << atlas::to_string(d.axis);
  if (d.sense != atlas::MotionSense::kNone) os << ' ' << atlas::to_string(d.sense);
  if (d.frequency_hz > 0.0) os << ' ' << std::setprecision(4) << d.frequency_hz << " Hz";
  if (d.amplitude_m > 0.0) os << ' ' << std::setprecision(4) << d.amplitude_m << " m";
  return os.str();
}

/// Per ordered clip pair: how many transitions and the cheapest one.
json pair_summary(const atlas::SetManifest& m) {
  std::map<std::pair<int, int>, json> best;
  for (const atlas::SetTransition& t : m.transitions) {
    json& b = best[{t.from_clip, t.to_clip}];
    if (b.is_null() || t.cost < b["cost"].get<double>()) {
      const long long count = b.is_null() ? 0 : b["count"].get<long long>();
      b = json{{"from", m.clips[static_cast<std::size_t>(t.from_clip)].name},
               {"to", m.clips[static_cast<std::size_t>(t.to_clip)].name},
               {"cost", t.cost},
               {"from_frame", t.from_frame},
               {"to_frame", t.to_frame},
               {"count", count}};
    }
    b["count"] = b["count"].get<long long>() + 1;
  }
  json out = json::array();
  for (auto& [key, b] : best) out.push_back(std::move(b));
  return out;
}

std::string mb(std::uintmax_t bytes) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(2) << static_cast<double>(bytes) / 1e6 << " MB";
  return os.str();
}

}  // namespace

bool is_set_path(const fs::path& path) {
  std::error_code ec;
  if (path.filename() == atlas::kSetManifestFile) return true;
  return fs::is_directory(path, ec) && fs::exists(path / atlas::kSetManifestFile, ec);
}

json set_summary(const fs::path& path) {
  const fs::path dir = atlas::set_dir_of(path);
  const atlas::SetManifest m = atlas::load_set_manifest(dir);
  std::uintmax_t total = bytes_on_disk(dir / atlas::kSetManifestFile);
  json clips = json::array();
  for (const atlas::SetClip& c : m.clips) {
    const std::uintmax_t atlas_bytes = bytes_on_disk(dir / c.atlas);
    const std::uintmax_t clip_bytes = c.clip.empty() ? 0 : bytes_on_disk(dir / c.clip);
    total += atlas_bytes + clip_bytes;
    clips.push_back(json{{"name", c.name},
                         {"motion", motion_text(c.motion)},
                         {"frames", c.frame_count},
                         {"fps", c.fps},
                         {"atlas", c.atlas},
                         {"atlas_bytes", atlas_bytes},
                         {"clip", c.clip},
                         {"clip_bytes", clip_bytes}});
  }
  return json{{"kind", "set"},
              {"path", (dir / atlas::kSetManifestFile).string()},
              {"name", m.name},
              {"version", m.version},
              {"bytes", total},
              {"clips", clips},
              {"transitions", m.transitions.size()},
              {"pairs", pair_summary(m)}};
}

void print_set_summary(const json& j, std::ostream& os) {
  os << j["path"].get<std::string>() << ": noodlepan set '" << j["name"].get<std::string>() << "' v" << j["version"]
     << ", " << j["clips"].size() << " clips, " << mb(j["bytes"].get<std::uintmax_t>()) << '\n';
  os << "  " << std::left << std::setw(16) << "clip" << std::setw(28) << "motion" << std::setw(8) << "frames"
     << std::setw(7) << "fps" << std::setw(11) << "clip.h5"
     << "atlas\n";
  for (const json& c : j["clips"]) {
    std::ostringstream fps;
    fps << std::setprecision(4) << c["fps"].get<double>();
    os << "  " << std::setw(16) << c["name"].get<std::string>() << std::setw(28) << c["motion"].get<std::string>()
       << std::setw(8) << c["frames"].get<int>() << std::setw(7) << fps.str() << std::setw(11)
       << mb(c["clip_bytes"].get<std::uintmax_t>()) << mb(c["atlas_bytes"].get<std::uintmax_t>()) << '\n';
  }
  os << "  transitions " << j["transitions"].get<std::size_t>() << " cross-clip\n";
  for (const json& p : j["pairs"]) {
    std::ostringstream cost;
    cost << std::fixed << std::setprecision(3) << p["cost"].get<double>();
    os << "    " << std::setw(30) << (p["from"].get<std::string>() + " -> " + p["to"].get<std::string>())
       << " cheapest " << cost.str() << " (frame " << p["from_frame"].get<int>() << " -> " << p["to_frame"].get<int>()
       << "), " << p["count"].get<long long>() << " transitions\n";
  }
  os << std::right;
}

}  // namespace np::bake
