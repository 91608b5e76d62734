// read_clip: loads and checks a whole clip.h5 (docs/clip-format.md).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "atlas/diagnostics.hpp"
#include "bake/clip/clip_io.hpp"
#include "bake/clip/h5_handle.hpp"

namespace np::clip {
namespace {

class Reader {
 public:
  explicit Reader(std::string path) : path_(std::move(path)) {}

  [[noreturn]] void fail(const std::string& where, const std::string& what, const std::string& fix) const {
    h5::last_error();  // clear HDF5's stack; the message says what matters
    throw UserError(ExitCode::kBadInput, Diagnostic{path_, 0, 0, where, what, fix});
  }
  [[noreturn]] void fail_damaged(const std::string& where, const std::string& what) const {
    const std::string detail = h5::last_error();
    throw UserError(ExitCode::kBadInput,
                    Diagnostic{path_, 0, 0, where, what + (detail.empty() ? "" : " (HDF5: " + detail + ")"),
                               "the file is truncated or damaged: bake it again"});
  }

  void open() {
    std::error_code ec;
    if (!std::filesystem::exists(path_, ec)) {
      fail("", "no such file", "check the path; 'bake simulate SCENE.yaml -o CLIP.h5' writes one");
    }
    if (std::filesystem::is_directory(path_, ec)) fail("", "is a directory, not a clip file", "pass the clip.h5 file");
    const htri_t is_h5 = H5Fis_hdf5(path_.c_str());
    if (is_h5 <= 0) {
      fail("", "not an HDF5 file (no HDF5 signature)",
           "pass a clip.h5 written by 'bake simulate'; if it is one, it is damaged: bake it again");
    }
    file_ = h5::file(H5Fopen(path_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
    if (!file_) fail_damaged("", "cannot open the HDF5 file");
  }

  void check_format(Clip& c) {
    const hid_t f = file_.get();
    const std::optional<std::string> format = h5::read_attr_string(f, "format");
    if (!format || *format != kFormat) {
      fail("/", format ? "root attribute 'format' is '" + *format + "', not '" + kFormat + "'"
                       : std::string("no root attribute 'format': not a noodlepan clip"),
           "pass a clip.h5 written by 'bake simulate'");
    }
    const std::optional<std::int64_t> version = h5::read_attr_int(f, "format_version");
    if (!version || *version < kOldestFormatVersion || *version > kFormatVersion) {
      fail("/", "unsupported format_version " + (version ? std::to_string(*version) : std::string("(missing)")),
           "this bake reads versions " + std::to_string(kOldestFormatVersion) + " to " + std::to_string(kFormatVersion) +
               "; use a matching bake or bake the clip again");
    }
    version_ = static_cast<int>(*version);
    if (h5::read_attr_int(f, "complete").value_or(0) != 1) {
      fail("/", "the bake writing this clip did not finish",
           "continue it with 'bake simulate SCENE.yaml -o CLIP.h5 --resume'");
    }
    c.generator = string_attr(f, "/", "generator");
    c.scene_yaml = string_attr(f, "/", "scene_yaml");
    c.seed = h5::read_attr_uint(f, "seed").value_or(0);
    if (!h5::read_attr_uint(f, "seed")) fail("/", "root attribute 'seed' is missing or not an integer", "bake it again");
    c.fps = number_attr(f, "/", "fps");
    if (!(c.fps > 0.0) || !std::isfinite(c.fps))
      fail("/", "root attribute 'fps' must be finite and > 0", "bake it again");
    h5::Id pan = h5::group(H5Lexists(f, "pan", H5P_DEFAULT) > 0 ? H5Gopen2(f, "/pan", H5P_DEFAULT) : -1);
    if (!pan) fail("/pan", "group is missing", "bake the clip again with this version of bake");
    c.pan_radius_m = number_attr(pan.get(), "/pan", "radius_m");
    c.wall_height_m = number_attr(pan.get(), "/pan", "wall_height_m");
    if (!(c.pan_radius_m > 0.0) || !std::isfinite(c.pan_radius_m)) {
      fail("/pan", "attribute 'radius_m' must be finite and > 0", "bake the clip again");
    }
    if (!(c.wall_height_m >= 0.0) || !std::isfinite(c.wall_height_m)) {
      fail("/pan", "attribute 'wall_height_m' must be finite and >= 0", "bake the clip again");
    }
  }

  /// Reads dataset `path` of rank `rank` converted to `mem_type`; checks its class is `cls`.
  template <class T>
  std::vector<T> read(const std::string& path, hid_t mem_type, H5T_class_t cls, std::size_t rank,
                      std::vector<hsize_t>& d) {
    if (!h5::exists(file_.get(), path)) fail(path, "dataset is missing", "bake the clip again");
    h5::Id ds = h5::dataset(H5Dopen2(file_.get(), path.c_str(), H5P_DEFAULT));
    if (!ds) fail_damaged(path, "cannot open the dataset");
    h5::Id t = h5::type(H5Dget_type(ds.get()));
    if (H5Tget_class(t.get()) != cls) {
      fail(path, std::string("has the wrong element type (expected ") + (cls == H5T_FLOAT ? "float" : "integer") + ")",
           "bake the clip again");
    }
    d = h5::dims(ds.get());
    if (d.size() != rank) {
      fail(path, "has rank " + std::to_string(d.size()) + ", expected " + std::to_string(rank), "bake the clip again");
    }
    const std::size_t n = stored_elements(ds.get(), path, d, sizeof(T));
    std::vector<T> out(n);
    if (n > 0 && H5Dread(ds.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.data()) < 0) {
      fail_damaged(path, "cannot read the dataset");
    }
    return out;
  }

  /// The element count of dataset `ds` with dims `d`, after checking that the file stores them:
  /// a few bytes of HDF5 can declare a shape of 2^60 elements that were never written.
  std::size_t stored_elements(hid_t ds, const std::string& path, const std::vector<hsize_t>& d,
                              std::size_t element_bytes) const {
    // deflate expands a stored byte to at most 1032 (its longest run); bake writes every chunk.
    constexpr hsize_t kMaxExpansion = 1032;
    constexpr hsize_t kSlackBytes = 4096;
    const hsize_t stored = H5Dget_storage_size(ds);
    const hsize_t limit = stored * kMaxExpansion + kSlackBytes;
    hsize_t bytes = element_bytes;
    for (hsize_t x : d) {
      if (x != 0 && bytes > limit / x) {
        fail(path, "declares " + shape(d) + " elements but stores only " + std::to_string(stored) + " bytes",
             "the file is truncated or damaged: bake it again");
      }
      bytes *= x;
    }
    return static_cast<std::size_t>(bytes / element_bytes);
  }

  /// Fails unless every value of dataset `path` is finite (and > 0 when `positive`).
  template <class T>
  void expect_finite(const std::string& path, const std::vector<T>& values, bool positive = false) const {
    for (std::size_t i = 0; i < values.size(); ++i) {
      const double v = static_cast<double>(values[i]);
      if (!std::isfinite(v) || (positive && !(v > 0.0))) {
        fail(path, "entry " + std::to_string(i) + " is " + (std::isfinite(v) ? "not > 0" : "not a finite number"),
             "the bake that wrote it went wrong: bake the clip again");
      }
    }
  }

  void expect_shape(const std::string& path, const std::vector<hsize_t>& got, const std::vector<hsize_t>& want,
                    const std::string& why) const {
    if (got == want) return;
    fail(path, "has shape " + shape(got) + ", expected " + shape(want) + " (" + why + ")", "bake the clip again");
  }

  void read_topology(Clip& c) {
    std::vector<hsize_t> d;
    c.strand_offsets = read<std::int32_t>("/topology/strand_offsets", H5T_NATIVE_INT32, H5T_INTEGER, 1, d);
    if (c.strand_offsets.size() < 2 || c.strand_offsets.front() != 0) {
      fail("/topology/strand_offsets", "must start at 0 and hold at least two entries", "bake the clip again");
    }
    for (std::size_t s = 0; s + 1 < c.strand_offsets.size(); ++s) {
      if (c.strand_offsets[s + 1] <= c.strand_offsets[s]) {
        fail("/topology/strand_offsets", "is not strictly increasing at entry " + std::to_string(s + 1),
             "bake the clip again");
      }
    }
    const auto S = static_cast<hsize_t>(c.strand_count());
    c.diameter_m = read<float>("/topology/diameter_m", H5T_NATIVE_FLOAT, H5T_FLOAT, 1, d);
    expect_shape("/topology/diameter_m", d, {S}, "S = " + std::to_string(S) + " strands in /topology/strand_offsets");
    expect_finite("/topology/diameter_m", c.diameter_m, true);
  }

  void read_frames(Clip& c) {
    std::vector<hsize_t> d;
    c.time_s = read<double>("/frames/time_s", H5T_NATIVE_DOUBLE, H5T_FLOAT, 1, d);
    const hsize_t F = d[0];
    const auto P = static_cast<hsize_t>(c.mass_count());
    const std::string f_why = "F = " + std::to_string(F) + " frames in /frames/time_s";
    c.positions = read<float>("/frames/positions", H5T_NATIVE_FLOAT, H5T_FLOAT, 3, d);
    expect_shape("/frames/positions", d, {F, P, 3},
                 f_why + ", P = " + std::to_string(P) + " masses in /topology/strand_offsets");
    c.tools = read<float>("/frames/tools", H5T_NATIVE_FLOAT, H5T_FLOAT, 3, d);
    expect_shape("/frames/tools", d, {F, d[1], 3}, f_why);
    c.centroid = read<float>("/frames/centroid", H5T_NATIVE_FLOAT, H5T_FLOAT, 2, d);
    expect_shape("/frames/centroid", d, {F, 3}, f_why);
    if (version_ >= 2) {  // version 1 had no pan pose: its pan stood still at the origin
      c.pan_pose = read<double>("/frames/pan_pose", H5T_NATIVE_DOUBLE, H5T_FLOAT, 2, d);
      expect_shape("/frames/pan_pose", d, {F, 7}, f_why);
    }
    c.stats.contacts = read<std::int32_t>("/frames/stats/contacts", H5T_NATIVE_INT32, H5T_INTEGER, 1, d);
    expect_shape("/frames/stats/contacts", d, {F}, f_why);
    c.stats.kinetic_energy = read<double>("/frames/stats/kinetic_energy", H5T_NATIVE_DOUBLE, H5T_FLOAT, 1, d);
    expect_shape("/frames/stats/kinetic_energy", d, {F}, f_why);
    c.stats.max_strain = read<float>("/frames/stats/max_strain", H5T_NATIVE_FLOAT, H5T_FLOAT, 1, d);
    expect_shape("/frames/stats/max_strain", d, {F}, f_why);
    c.stats.interpenetrations =
        read<std::int32_t>("/frames/stats/interpenetrations", H5T_NATIVE_INT32, H5T_INTEGER, 1, d);
    expect_shape("/frames/stats/interpenetrations", d, {F}, f_why);
    expect_finite("/frames/time_s", c.time_s);
    expect_finite("/frames/positions", c.positions);
    expect_finite("/frames/tools", c.tools);
    expect_finite("/frames/centroid", c.centroid);
    expect_finite("/frames/pan_pose", c.pan_pose);
    for (std::size_t i = 1; i < c.time_s.size(); ++i) {
      if (!(c.time_s[i] > c.time_s[i - 1])) {
        fail("/frames/time_s", "is not strictly increasing at frame " + std::to_string(i), "bake the clip again");
      }
    }
    h5::Id tools = h5::dataset(H5Dopen2(file_.get(), "/frames/tools", H5P_DEFAULT));
    c.tool_radius_m = tools ? h5::read_attr_double(tools.get(), "radius_m").value_or(0.0) : 0.0;
  }

 private:
  static std::string shape(const std::vector<hsize_t>& d) {
    std::ostringstream os;
    os << '[';
    for (std::size_t i = 0; i < d.size(); ++i) os << (i ? ", " : "") << d[i];
    os << ']';
    return os.str();
  }
  std::string string_attr(hid_t obj, const std::string& where, const char* name) const {
    const std::optional<std::string> v = h5::read_attr_string(obj, name);
    if (!v) fail(where, std::string("attribute '") + name + "' is missing or not a string", "bake the clip again");
    return *v;
  }
  double number_attr(hid_t obj, const std::string& where, const char* name) const {
    const std::optional<double> v = h5::read_attr_double(obj, name);
    if (!v) fail(where, std::string("attribute '") + name + "' is missing or not a number", "bake the clip again");
    return *v;
  }

  std::string path_;
  h5::Id file_;
  int version_ = kFormatVersion;
};

}  // namespace

Clip read_clip(const std::string& path) {
  h5::silence_errors();
  Reader r(path);
  Clip c;
  r.open();
  r.check_format(c);
  r.read_topology(c);
  r.read_frames(c);
  return c;
}

std::string read_clip_scene(const std::string& path) {
  h5::silence_errors();
  Reader r(path);
  Clip c;
  r.open();
  r.check_format(c);
  return c.scene_yaml;
}

void write_clip(const Clip& clip, const std::string& path) {
  ClipHeader h;
  h.generator = clip.generator;
  h.scene_yaml = clip.scene_yaml;
  h.seed = clip.seed;
  h.pan_radius_m = clip.pan_radius_m;
  h.wall_height_m = clip.wall_height_m;
  h.fps = clip.fps;
  h.tool_radius_m = clip.tool_radius_m;
  h.strand_offsets = clip.strand_offsets;
  h.diameter_m = clip.diameter_m;
  h.tool_count = clip.tool_count();
  ClipWriter w = ClipWriter::create(path, h);
  const auto P = static_cast<std::size_t>(clip.mass_count());
  const auto T = static_cast<std::size_t>(h.tool_count);
  for (int f = 0; f < clip.frame_count(); ++f) {
    const auto fi = static_cast<std::size_t>(f);
    FrameRecord fr;
    fr.time_s = clip.time_s[fi];
    fr.positions = std::span<const float>(clip.positions.data() + fi * P * 3, P * 3);
    fr.tools = std::span<const float>(clip.tools.data() + fi * T * 3, T * 3);
    fr.centroid = {clip.centroid[fi * 3], clip.centroid[fi * 3 + 1], clip.centroid[fi * 3 + 2]};
    if (!clip.pan_pose.empty()) std::copy_n(clip.pan_pose.data() + fi * 7, 7, fr.pan_pose.begin());
    fr.contacts = clip.stats.contacts[fi];
    fr.kinetic_energy = clip.stats.kinetic_energy[fi];
    fr.max_strain = clip.stats.max_strain[fi];
    fr.interpenetrations = clip.stats.interpenetrations[fi];
    w.append(fr);
  }
  w.finalize();
}

}  // namespace np::clip
