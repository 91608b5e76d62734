// Fuzzes read_clip's checks of a clip.h5's layout, not HDF5's byte parser (libhdf5 is not ours):
// the input bytes decode into a layout (which attributes and datasets exist, their element types,
// ranks, shapes and values), the harness writes that file with the HDF5 C API and read_clip must
// either reject it with a UserError (exit 2) or return a clip whose every array agrees in size
// and holds finite numbers. Running out of bytes decodes as "the proper value", so the empty
// input is a valid clip and every seed is a short list of deviations from one.
#include <fuzzer/FuzzedDataProvider.h>
#include <hdf5.h>
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "bake/clip/clip_io.hpp"
#include "tests/fuzz/fuzz_check.hpp"

namespace {

enum class Kind { kMissing, kString, kInt, kUInt, kDouble };

/// Writes a scalar attribute `name` of `kind` on `obj` (nothing for kMissing).
void put_attr(hid_t obj, const char* name, Kind kind, double number, const std::string& text) {
  if (kind == Kind::kMissing) return;
  const hid_t sp = H5Screate(H5S_SCALAR);
  if (kind == Kind::kString) {
    const hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, H5T_VARIABLE);
    const char* p = text.c_str();
    const hid_t a = H5Acreate2(obj, name, t, sp, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, t, &p);
    H5Aclose(a);
    H5Tclose(t);
  } else {
    const hid_t file_type = kind == Kind::kInt ? H5T_STD_I64LE : kind == Kind::kUInt ? H5T_STD_U64LE : H5T_IEEE_F64LE;
    const hid_t a = H5Acreate2(obj, name, file_type, sp, H5P_DEFAULT, H5P_DEFAULT);
    H5Awrite(a, H5T_NATIVE_DOUBLE, &number);  // HDF5 converts (and clamps) to the file type
    H5Aclose(a);
  }
  H5Sclose(sp);
}

double special_number(FuzzedDataProvider& in) {
  constexpr double kSpecial[] = {std::numeric_limits<double>::quiet_NaN(),
                                 std::numeric_limits<double>::infinity(),
                                 -std::numeric_limits<double>::infinity(),
                                 0.0,
                                 -1.0,
                                 1e300,
                                 -1e300,
                                 2.5,
                                 static_cast<double>(std::numeric_limits<std::int32_t>::max())};
  return in.PickValueInArray(kSpecial);
}

/// An attribute that usually is what a bake writes, else missing, of another kind, or odd-valued.
void fuzz_attr(hid_t obj, const char* name, Kind proper, double number, const std::string& text,
               FuzzedDataProvider& in) {
  const int choice = in.ConsumeIntegralInRange(0, 7);
  if (choice <= 3) return put_attr(obj, name, proper, number, text);
  if (choice == 4) return;
  const Kind kind = choice == 5 ? proper : static_cast<Kind>(in.ConsumeIntegralInRange(1, 4));
  const double odd = in.ConsumeBool() ? special_number(in) : in.ConsumeFloatingPoint<double>();
  put_attr(obj, name, kind, odd, in.ConsumeRandomLengthString(32));
}

void write_root_attrs(hid_t f, FuzzedDataProvider& in) {
  fuzz_attr(f, "format", Kind::kString, 0, np::clip::kFormat, in);
  fuzz_attr(f, "format_version", Kind::kInt, np::clip::kFormatVersion, "", in);
  fuzz_attr(f, "complete", Kind::kInt, 1, "", in);
  fuzz_attr(f, "generator", Kind::kString, 0, "bake fuzz", in);
  fuzz_attr(f, "scene_yaml", Kind::kString, 0, "scene: {name: fuzz}\n", in);
  fuzz_attr(f, "seed", Kind::kUInt, 7, "", in);
  fuzz_attr(f, "fps", Kind::kDouble, 30, "", in);
  if (in.ConsumeIntegralInRange(0, 7) == 7) return;  // no /pan group
  const hid_t pan = H5Gcreate2(f, "/pan", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  fuzz_attr(pan, "radius_m", Kind::kDouble, 0.12, "", in);
  fuzz_attr(pan, "wall_height_m", Kind::kDouble, 0.04, "", in);
  H5Gclose(pan);
}

/// One dataset as a bake writes it: its element class, shape and values.
struct Dataset {
  const char* path;
  bool is_float;
  std::vector<hsize_t> dims;
  std::vector<double> values;  ///< dims' product of them, converted to the file type by HDF5
};

hid_t file_type_of(bool is_float, FuzzedDataProvider& in, bool other_width) {
  if (!other_width) return is_float ? H5T_IEEE_F32LE : H5T_STD_I32LE;
  const hid_t kFloat[] = {H5T_IEEE_F64LE, H5T_IEEE_F32BE};
  const hid_t kInt[] = {H5T_STD_I64LE, H5T_STD_U8LE, H5T_STD_I16BE};
  return is_float ? in.PickValueInArray(kFloat) : in.PickValueInArray(kInt);
}

/// Writes `d` (or leaves its values unwritten when `unwritten`, a file that only declares them).
void put_dataset(hid_t f, const Dataset& d, hid_t file_type, bool unwritten) {
  const hid_t lcpl = H5Pcreate(H5P_LINK_CREATE);
  H5Pset_create_intermediate_group(lcpl, 1);
  const hid_t dcpl = H5Pcreate(H5P_DATASET_CREATE);
  std::vector<hsize_t> chunk(d.dims.size());
  for (std::size_t i = 0; i < chunk.size(); ++i) chunk[i] = d.dims[i] == 0 ? 1 : std::min<hsize_t>(d.dims[i], 16);
  if (!chunk.empty()) H5Pset_chunk(dcpl, static_cast<int>(chunk.size()), chunk.data());
  std::vector<hsize_t> max_dims(d.dims.size(), H5S_UNLIMITED);
  const hid_t sp = H5Screate_simple(static_cast<int>(d.dims.size()), d.dims.data(), max_dims.data());
  const hid_t ds = H5Dcreate2(f, d.path, file_type, sp, lcpl, dcpl, H5P_DEFAULT);
  if (!unwritten && !d.values.empty()) H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, d.values.data());
  H5Dclose(ds);
  H5Sclose(sp);
  H5Pclose(dcpl);
  H5Pclose(lcpl);
}

std::size_t element_count(const std::vector<hsize_t>& dims) {
  std::size_t n = 1;
  for (hsize_t x : dims) n *= static_cast<std::size_t>(x);
  return n;
}

/// Writes `d` as a bake would, or with one deviation: missing, other class, other rank, a dimension
/// off, a huge declared shape with nothing stored, an odd value, another width of the same class.
void fuzz_dataset(hid_t f, Dataset d, FuzzedDataProvider& in) {
  const int mode = in.ConsumeIntegralInRange(0, 15);
  if (mode == 9) return;
  bool is_float = d.is_float;
  bool unwritten = false;
  if (mode == 10) is_float = !is_float;
  if (mode == 11) {
    if (d.dims.size() > 1 && in.ConsumeBool()) {
      d.dims.pop_back();
    } else {
      d.dims.push_back(1);
    }
  }
  if (mode == 12 && !d.dims.empty()) {
    hsize_t& x = d.dims[in.ConsumeIntegralInRange<std::size_t>(0, d.dims.size() - 1)];
    x = in.ConsumeBool() || x == 0 ? x + in.ConsumeIntegralInRange(1, 3) : x - 1;
  }
  if (mode == 13 && !d.dims.empty()) {
    d.dims[0] = (d.dims[0] + 1) << in.ConsumeIntegralInRange(16, 40);
    unwritten = true;
  }
  d.values.resize(unwritten ? 0 : element_count(d.dims), 0.0);
  if (mode == 14 && !d.values.empty()) {
    const std::size_t i = in.ConsumeIntegralInRange<std::size_t>(0, d.values.size() - 1);
    d.values[i] = in.ConsumeBool() ? special_number(in) : in.ConsumeFloatingPoint<double>();
  }
  put_dataset(f, d, file_type_of(is_float, in, mode == 15), unwritten);
}

/// The clip's sizes: S strands of 1..3 masses, F frames, T tools.
struct Sizes {
  std::vector<double> offsets{0.0};
  hsize_t frames = 0;
  hsize_t tools = 0;
  hsize_t masses() const { return static_cast<hsize_t>(offsets.back()); }
  hsize_t strands() const { return offsets.size() - 1; }
};

Sizes decode_sizes(FuzzedDataProvider& in) {
  Sizes s;
  const int strands = 1 + in.ConsumeIntegralInRange(0, 3);
  for (int i = 0; i < strands; ++i) s.offsets.push_back(s.offsets.back() + 2 + in.ConsumeIntegralInRange(0, 2));
  s.frames = 2 + in.ConsumeIntegralInRange<hsize_t>(0, 3);
  s.tools = 1 + in.ConsumeIntegralInRange<hsize_t>(0, 1);
  return s;
}

void write_datasets(hid_t f, const Sizes& s, FuzzedDataProvider& in) {
  const hsize_t F = s.frames;
  const hsize_t P = s.masses();
  std::vector<double> time(F);
  for (hsize_t i = 0; i < F; ++i) time[i] = static_cast<double>(i) / 30.0;
  std::vector<double> pose(F * 7, 0.0);
  for (hsize_t i = 0; i < F; ++i) pose[i * 7 + 3] = 1.0;  // identity quaternion w
  fuzz_dataset(f, {"/topology/strand_offsets", false, {s.strands() + 1}, s.offsets}, in);
  fuzz_dataset(f, {"/topology/diameter_m", true, {s.strands()}, std::vector<double>(s.strands(), 0.005)}, in);
  fuzz_dataset(f, {"/frames/time_s", true, {F}, time}, in);
  fuzz_dataset(f, {"/frames/positions", true, {F, P, 3}, {}}, in);
  fuzz_dataset(f, {"/frames/tools", true, {F, s.tools, 3}, {}}, in);
  fuzz_dataset(f, {"/frames/centroid", true, {F, 3}, {}}, in);
  fuzz_dataset(f, {"/frames/pan_pose", true, {F, 7}, pose}, in);
  fuzz_dataset(f, {"/frames/stats/contacts", false, {F}, {}}, in);
  fuzz_dataset(f, {"/frames/stats/kinetic_energy", true, {F}, {}}, in);
  fuzz_dataset(f, {"/frames/stats/max_strain", true, {F}, {}}, in);
  fuzz_dataset(f, {"/frames/stats/interpenetrations", false, {F}, {}}, in);
}

/// Writes the decoded layout to `path` through the core driver (one write when the file closes).
void write_layout(const std::string& path, FuzzedDataProvider& in) {
  const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
  H5Pset_fapl_core(fapl, 1 << 16, 1);
  const hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
  H5Pclose(fapl);
  if (f < 0) np::fuzz::broken("cannot create the layout file", path);
  const Sizes s = decode_sizes(in);
  write_root_attrs(f, in);
  write_datasets(f, s, in);
  H5Fclose(f);
}

bool all_finite(const auto& values) {
  for (const auto v : values) {
    if (!std::isfinite(static_cast<double>(v))) return false;
  }
  return true;
}

/// What the renderer relies on in a clip read_clip accepted.
void check_accepted(const np::clip::Clip& c) {
  const auto F = static_cast<std::size_t>(c.frame_count());
  const auto P = static_cast<std::size_t>(c.mass_count());
  const auto S = static_cast<std::size_t>(c.strand_count());
  if (c.positions.size() != F * P * 3 || c.centroid.size() != F * 3 || c.tools.size() % (F * 3 + (F == 0)) != 0 ||
      c.diameter_m.size() != S || (!c.pan_pose.empty() && c.pan_pose.size() != F * 7) || c.stats.contacts.size() != F ||
      c.stats.kinetic_energy.size() != F || c.stats.max_strain.size() != F || c.stats.interpenetrations.size() != F) {
    np::fuzz::broken("accepted clip's arrays disagree in size", std::to_string(F));
  }
  if (!all_finite(c.time_s) || !all_finite(c.positions) || !all_finite(c.tools) || !all_finite(c.centroid) ||
      !all_finite(c.pan_pose) || !all_finite(c.diameter_m)) {
    np::fuzz::broken("accepted clip holds a non-finite number", "");
  }
  if (!std::isfinite(c.fps) || !(c.fps > 0) || !(c.pan_radius_m > 0) || !std::isfinite(c.pan_radius_m) ||
      !(c.wall_height_m >= 0) || !std::isfinite(c.wall_height_m)) {
    np::fuzz::broken("accepted clip has a non-positive or non-finite fps, pan radius or wall height", "");
  }
  for (float d : c.diameter_m) {
    if (!(d > 0)) np::fuzz::broken("accepted clip has a strand diameter <= 0", std::to_string(d));
  }
}

const std::string& scratch_path() {
  static const std::string path = "/dev/shm/np_clip_fuzz_" + std::to_string(getpid()) + ".h5";
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  FuzzedDataProvider in(data, size);
  write_layout(scratch_path(), in);
  try {
    check_accepted(np::clip::read_clip(scratch_path()));
  } catch (const np::UserError& e) {
    if (e.code() != np::ExitCode::kBadInput) np::fuzz::broken("clip error is not exit 2", e.what());
    np::fuzz::check_line(e.what());
  }
  unlink(scratch_path().c_str());
  return 0;
}
