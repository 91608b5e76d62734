#include "bake/clip/h5_handle.hpp"

#include <mutex>

namespace np::clip::h5 {

void silence_errors() {
  static std::once_flag once;
  std::call_once(once, [] {
    // Every handle is closed by its owner (h5::Id). HDF5's own exit-time cleanup would only
    // retry what already failed: a file whose flush failed on a full disk made it crash (SIGSEGV
    // after our error line). It must be turned off before the library initialises.
    H5dont_atexit();
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  });
}

std::string last_error() {
  std::string innermost;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_UPWARD,
      [](unsigned n, const H5E_error2_t* e, void* out) -> herr_t {
        // Walking upward, entry 0 is the innermost (most specific) message.
        if (n == 0 && e->desc != nullptr) *static_cast<std::string*>(out) = e->desc;
        return 0;
      },
      &innermost);
  H5Eclear2(H5E_DEFAULT);
  // A failed write's description carries the time, descriptor and buffer address around the
  // system's own words; the line keeps those ("No space left on device").
  const std::string key = "error message = '";
  const std::size_t at = innermost.find(key);
  if (at != std::string::npos) {
    const std::size_t begin = at + key.size();
    const std::size_t end = innermost.find('\'', begin);
    if (end != std::string::npos) return innermost.substr(begin, end - begin);
  }
  return innermost;
}

bool exists(hid_t loc, const std::string& path) {
  std::size_t pos = 0;
  while (pos < path.size()) {
    std::size_t next = path.find('/', pos + 1);
    if (next == std::string::npos) next = path.size();
    const std::string prefix = path.substr(0, next);
    if (prefix != "/" && H5Lexists(loc, prefix.c_str(), H5P_DEFAULT) <= 0) return false;
    pos = next;
  }
  return true;
}

namespace {

bool write_scalar_attr(hid_t obj, const char* name, hid_t file_type, hid_t mem_type, const void* value) {
  if (H5Aexists(obj, name) > 0 && H5Adelete(obj, name) < 0) return false;
  Id sp = space(H5Screate(H5S_SCALAR));
  Id a = attr(H5Acreate2(obj, name, file_type, sp.get(), H5P_DEFAULT, H5P_DEFAULT));
  return a && H5Awrite(a.get(), mem_type, value) >= 0;
}

Id open_attr(hid_t obj, const char* name) {
  if (H5Aexists(obj, name) <= 0) return {};
  return attr(H5Aopen(obj, name, H5P_DEFAULT));
}

template <class T>
std::optional<T> read_numeric(hid_t obj, const char* name, hid_t mem_type) {
  Id a = open_attr(obj, name);
  if (!a) return std::nullopt;
  Id t = type(H5Aget_type(a.get()));
  const H5T_class_t cls = H5Tget_class(t.get());
  if (cls != H5T_INTEGER && cls != H5T_FLOAT) return std::nullopt;
  Id sp = space(H5Aget_space(a.get()));
  if (H5Sget_simple_extent_npoints(sp.get()) != 1) return std::nullopt;
  T v{};
  if (H5Aread(a.get(), mem_type, &v) < 0) return std::nullopt;
  return v;
}

}  // namespace

bool write_attr(hid_t obj, const char* name, const std::string& value) {
  Id t = type(H5Tcopy(H5T_C_S1));
  H5Tset_size(t.get(), H5T_VARIABLE);
  H5Tset_cset(t.get(), H5T_CSET_UTF8);
  const char* p = value.c_str();
  return write_scalar_attr(obj, name, t.get(), t.get(), &p);
}
bool write_attr(hid_t obj, const char* name, double value) {
  return write_scalar_attr(obj, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, &value);
}
bool write_attr(hid_t obj, const char* name, std::int32_t value) {
  return write_scalar_attr(obj, name, H5T_STD_I32LE, H5T_NATIVE_INT32, &value);
}
bool write_attr(hid_t obj, const char* name, std::int64_t value) {
  return write_scalar_attr(obj, name, H5T_STD_I64LE, H5T_NATIVE_INT64, &value);
}
bool write_attr(hid_t obj, const char* name, std::uint64_t value) {
  return write_scalar_attr(obj, name, H5T_STD_U64LE, H5T_NATIVE_UINT64, &value);
}

std::optional<std::string> read_attr_string(hid_t obj, const char* name) {
  Id a = open_attr(obj, name);
  if (!a) return std::nullopt;
  Id t = type(H5Aget_type(a.get()));
  if (H5Tget_class(t.get()) != H5T_STRING) return std::nullopt;
  Id sp = space(H5Aget_space(a.get()));
  if (H5Sget_simple_extent_npoints(sp.get()) != 1) return std::nullopt;
  if (H5Tis_variable_str(t.get()) > 0) {
    Id mem = type(H5Tcopy(H5T_C_S1));
    H5Tset_size(mem.get(), H5T_VARIABLE);
    H5Tset_cset(mem.get(), H5Tget_cset(t.get()));
    char* p = nullptr;
    if (H5Aread(a.get(), mem.get(), &p) < 0) return std::nullopt;
    std::string s = p != nullptr ? std::string(p) : std::string();
    H5free_memory(p);
    return s;
  }
  const std::size_t n = H5Tget_size(t.get());
  std::string s(n, '\0');
  if (H5Aread(a.get(), t.get(), s.data()) < 0) return std::nullopt;
  s.resize(s.find('\0') == std::string::npos ? n : s.find('\0'));
  return s;
}

std::optional<double> read_attr_double(hid_t obj, const char* name) {
  return read_numeric<double>(obj, name, H5T_NATIVE_DOUBLE);
}
std::optional<std::int64_t> read_attr_int(hid_t obj, const char* name) {
  return read_numeric<std::int64_t>(obj, name, H5T_NATIVE_INT64);
}
std::optional<std::uint64_t> read_attr_uint(hid_t obj, const char* name) {
  return read_numeric<std::uint64_t>(obj, name, H5T_NATIVE_UINT64);
}

std::vector<hsize_t> dims(hid_t ds) {
  Id sp = space(H5Dget_space(ds));
  const int rank = H5Sget_simple_extent_ndims(sp.get());
  if (rank < 0) return {};
  std::vector<hsize_t> d(static_cast<std::size_t>(rank));
  H5Sget_simple_extent_dims(sp.get(), d.data(), nullptr);
  return d;
}

}  // namespace np::clip::h5
