#pragma once
/// \file h5_handle.hpp
/// Internal to np_clip: owning HDF5 ids and the few attribute/dataset helpers the clip reader and
/// writer share. Nothing outside bake/clip includes this (the rest of the project never sees HDF5).

#include <hdf5.h>

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace np::clip::h5 {

/// An HDF5 id closed with the matching H5?close when it goes out of scope.
class Id {
 public:
  using Closer = herr_t (*)(hid_t);
  Id() = default;
  Id(hid_t id, Closer close) : id_(id), close_(close) {}
  Id(Id&& o) noexcept : id_(std::exchange(o.id_, H5I_INVALID_HID)), close_(o.close_) {}
  Id& operator=(Id&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = std::exchange(o.id_, H5I_INVALID_HID);
      close_ = o.close_;
    }
    return *this;
  }
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  ~Id() { reset(); }

  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  explicit operator bool() const { return valid(); }
  /// Gives up ownership without closing.
  hid_t release() { return std::exchange(id_, H5I_INVALID_HID); }
  void reset() {
    if (id_ >= 0 && close_ != nullptr) close_(id_);
    id_ = H5I_INVALID_HID;
  }

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer close_ = nullptr;
};

inline Id file(hid_t id) { return Id(id, H5Fclose); }
inline Id group(hid_t id) { return Id(id, H5Gclose); }
inline Id dataset(hid_t id) { return Id(id, H5Dclose); }
inline Id space(hid_t id) { return Id(id, H5Sclose); }
inline Id type(hid_t id) { return Id(id, H5Tclose); }
inline Id plist(hid_t id) { return Id(id, H5Pclose); }
inline Id attr(hid_t id) { return Id(id, H5Aclose); }

/// A dataset (H5P_DATASET_CREATE) or group (H5P_GROUP_CREATE) creation list that stores no
/// modification times: a clip's bytes then depend on what it holds, not on when it was baked.
inline Id untimed(hid_t plist_class) {
  Id p = plist(H5Pcreate(plist_class));
  H5Pset_obj_track_times(p.get(), 0);
  return p;
}

/// Turns off HDF5's automatic printing of its error stack (once per process); errors are
/// reported by us, as one line each.
void silence_errors();
/// The innermost message on HDF5's current error stack ("" if none), for diagnostics.
std::string last_error();

/// True if every component of the absolute `path` ("/frames/stats/contacts") exists under `loc`.
bool exists(hid_t loc, const std::string& path);

/// Attribute writers on `obj` (replacing an attribute of the same name). Return false on failure.
bool write_attr(hid_t obj, const char* name, const std::string& value);
bool write_attr(hid_t obj, const char* name, double value);
bool write_attr(hid_t obj, const char* name, std::int32_t value);
bool write_attr(hid_t obj, const char* name, std::int64_t value);
bool write_attr(hid_t obj, const char* name, std::uint64_t value);

/// Attribute readers; nullopt when absent or of the wrong kind (string vs number).
std::optional<std::string> read_attr_string(hid_t obj, const char* name);
std::optional<double> read_attr_double(hid_t obj, const char* name);
std::optional<std::int64_t> read_attr_int(hid_t obj, const char* name);
std::optional<std::uint64_t> read_attr_uint(hid_t obj, const char* name);

/// The current dimensions of dataset `ds`.
std::vector<hsize_t> dims(hid_t ds);

}  // namespace np::clip::h5
