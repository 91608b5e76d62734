// ClipWriter: streams clip.h5 frame by frame, with checkpoints and resume (docs/clip-format.md).
#include <cstdio>
#include <optional>
#include <utility>

#include "atlas/diagnostics.hpp"
#include "atlas/staged_path.hpp"
#include "bake/clip/clip_io.hpp"
#include "bake/clip/h5_handle.hpp"

namespace np::clip {
namespace {

constexpr int kDeflateLevel = 4;

[[noreturn]] void fail_write(const std::filesystem::path& path, const std::string& where, const std::string& what) {
  const std::string detail = h5::last_error();
  throw UserError(ExitCode::kIo,
                  Diagnostic{path.string(), 0, 0, where, what + (detail.empty() ? "" : " (HDF5: " + detail + ")"),
                             "check free disk space and permissions of the output directory"});
}

/// Creates an extendible dataset whose first dimension counts frames. `row` is one frame's shape.
h5::Id create_frames_dataset(hid_t loc, const char* name, hid_t file_type, std::vector<hsize_t> row,
                             hsize_t rows_per_chunk, bool compress) {
  std::vector<hsize_t> cur{0};
  std::vector<hsize_t> max{H5S_UNLIMITED};
  std::vector<hsize_t> chunk{rows_per_chunk};
  for (hsize_t d : row) {
    cur.push_back(d);
    max.push_back(d == 0 ? H5S_UNLIMITED : d);  // a chunk dimension must fit the maximum
    chunk.push_back(d == 0 ? 1 : d);
  }
  h5::Id sp = h5::space(H5Screate_simple(static_cast<int>(cur.size()), cur.data(), max.data()));
  h5::Id dcpl = h5::untimed(H5P_DATASET_CREATE);
  H5Pset_chunk(dcpl.get(), static_cast<int>(chunk.size()), chunk.data());
  if (compress) {
    H5Pset_shuffle(dcpl.get());
    H5Pset_deflate(dcpl.get(), kDeflateLevel);
  }
  return h5::dataset(H5Dcreate2(loc, name, file_type, sp.get(), H5P_DEFAULT, dcpl.get(), H5P_DEFAULT));
}

/// Row `frame` of a dataset of extent `d`: the file space selecting it, the memory space of one
/// row, and the row's element count.
struct RowSelection {
  h5::Id file_space, mem_space;
  hsize_t elements = 0;
};

std::optional<RowSelection> select_row(hid_t ds, const std::vector<hsize_t>& d, std::int64_t frame) {
  RowSelection r;
  r.file_space = h5::space(H5Dget_space(ds));
  std::vector<hsize_t> start(d.size(), 0);
  std::vector<hsize_t> count = d;
  start[0] = static_cast<hsize_t>(frame);
  count[0] = 1;
  if (H5Sselect_hyperslab(r.file_space.get(), H5S_SELECT_SET, start.data(), nullptr, count.data(), nullptr) < 0) {
    return std::nullopt;
  }
  r.mem_space = h5::space(H5Screate_simple(static_cast<int>(count.size()), count.data(), nullptr));
  r.elements = 1;
  for (hsize_t c : count) r.elements *= c;
  return r;
}

/// Grows `ds` to `frame + 1` rows and writes row `frame` from `data`.
bool write_row(hid_t ds, hid_t mem_type, std::int64_t frame, const void* data) {
  std::vector<hsize_t> d = h5::dims(ds);
  if (d.empty()) return false;
  d[0] = static_cast<hsize_t>(frame + 1);
  if (H5Dset_extent(ds, d.data()) < 0) return false;
  const std::optional<RowSelection> r = select_row(ds, d, frame);
  return r &&
         (r->elements == 0 || H5Dwrite(ds, mem_type, r->mem_space.get(), r->file_space.get(), H5P_DEFAULT, data) >= 0);
}

/// Reads row `frame` of `ds` into `data`.
bool read_row(hid_t ds, hid_t mem_type, std::int64_t frame, void* data) {
  const std::vector<hsize_t> d = h5::dims(ds);
  if (d.empty() || static_cast<hsize_t>(frame) >= d[0]) return false;
  const std::optional<RowSelection> r = select_row(ds, d, frame);
  return r &&
         (r->elements == 0 || H5Dread(ds, mem_type, r->mem_space.get(), r->file_space.get(), H5P_DEFAULT, data) >= 0);
}

bool write_1d(hid_t loc, const char* name, hid_t file_type, hid_t mem_type, const void* data, hsize_t n) {
  h5::Id sp = h5::space(H5Screate_simple(1, &n, nullptr));
  h5::Id ds = h5::dataset(
      H5Dcreate2(loc, name, file_type, sp.get(), H5P_DEFAULT, h5::untimed(H5P_DATASET_CREATE).get(), H5P_DEFAULT));
  if (!ds) return false;
  return n == 0 || H5Dwrite(ds.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) >= 0;
}

/// /topology/connectivity: [S, M] mass indices when every noodle has M masses (XDMF Polyline),
/// else XDMF "Mixed" records (2, n, i0 .. in-1) one after another.
bool write_connectivity(hid_t topo, const std::vector<std::int32_t>& offsets, const std::vector<std::int32_t>& c) {
  const int masses = uniform_strand_masses(offsets);
  if (masses > 0) {
    const hsize_t d[2] = {offsets.size() - 1, static_cast<hsize_t>(masses)};
    h5::Id sp = h5::space(H5Screate_simple(2, d, nullptr));
    h5::Id ds = h5::dataset(H5Dcreate2(topo, "connectivity", H5T_STD_I32LE, sp.get(), H5P_DEFAULT,
                                       h5::untimed(H5P_DATASET_CREATE).get(), H5P_DEFAULT));
    return ds && (c.empty() || H5Dwrite(ds.get(), H5T_NATIVE_INT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, c.data()) >= 0);
  }
  return write_1d(topo, "connectivity", H5T_STD_I32LE, H5T_NATIVE_INT32, c.data(), c.size());
}

}  // namespace

int uniform_strand_masses(const std::vector<std::int32_t>& offsets) {
  if (offsets.size() < 2) return 0;
  const std::int32_t m = offsets[1] - offsets[0];
  for (std::size_t s = 1; s + 1 < offsets.size(); ++s) {
    if (offsets[s + 1] - offsets[s] != m) return 0;
  }
  return m;
}

std::vector<std::int32_t> polyline_connectivity(const std::vector<std::int32_t>& offsets) {
  std::vector<std::int32_t> c;
  const bool uniform = uniform_strand_masses(offsets) > 0;
  for (std::size_t s = 0; s + 1 < offsets.size(); ++s) {
    if (!uniform) {
      c.push_back(2);  // XDMF topology code of a Polyline inside a Mixed topology
      c.push_back(offsets[s + 1] - offsets[s]);
    }
    for (std::int32_t i = offsets[s]; i < offsets[s + 1]; ++i) c.push_back(i);
  }
  return c;
}

const CheckpointField* Checkpoint::find(const std::string& name) const {
  for (const CheckpointField& f : fields) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

struct ClipWriter::Impl {
  std::filesystem::path path;
  ClipHeader header;
  h5::Id file;
  h5::Id time, positions, tools, centroid, pan_pose, contacts, kinetic_energy, max_strain, interpenetrations;
  std::int64_t frames = 0;
  std::optional<Checkpoint> resumed;

  /// Appends one frame to every /frames dataset.
  void append(const FrameRecord& fr);
  /// Writes /checkpoint's fields and frame count and flushes HDF5's buffers (no fsync).
  void store_checkpoint(const std::vector<CheckpointField>& fields, std::int64_t frame_count);
  /// Writes frames [0, cp.frame_count) of `from` as a bake would have, with `from`'s checkpoint.
  /// Nothing is flushed past the schedule (a flush moves where HDF5 puts the chunks), so this
  /// file replaces `from` only at its next checkpoint; until then `from` is what a crash keeps.
  void replay(const Impl& from, const Checkpoint& cp, const std::function<bool(std::int64_t frames)>& checkpoint_after);
  /// After a durable checkpoint of a replayed file: renames it onto the partial it replaces.
  void take_the_partials_place();

  std::filesystem::path replaces;  ///< the partial this file will replace; empty once it has

  void open_frame_datasets() {
    auto open = [&](const char* p) {
      h5::Id ds = h5::dataset(H5Dopen2(file.get(), p, H5P_DEFAULT));
      if (!ds) {
        throw UserError(ExitCode::kBadInput, Diagnostic{path.string(), 0, 0, p, "dataset is missing or unreadable",
                                                        "delete the partial file and bake again without --resume"});
      }
      return ds;
    };
    time = open("/frames/time_s");
    positions = open("/frames/positions");
    tools = open("/frames/tools");
    centroid = open("/frames/centroid");
    pan_pose = open("/frames/pan_pose");
    contacts = open("/frames/stats/contacts");
    kinetic_energy = open("/frames/stats/kinetic_energy");
    max_strain = open("/frames/stats/max_strain");
    interpenetrations = open("/frames/stats/interpenetrations");
  }

  void create_layout() {
    const hid_t f = file.get();
    const ClipHeader& h = header;
    bool ok = h5::write_attr(f, "format", std::string(kFormat)) &&
              h5::write_attr(f, "format_version", static_cast<std::int32_t>(kFormatVersion)) &&
              h5::write_attr(f, "generator", h.generator) && h5::write_attr(f, "scene_yaml", h.scene_yaml) &&
              h5::write_attr(f, "seed", h.seed) && h5::write_attr(f, "fps", h.fps) &&
              h5::write_attr(f, "complete", static_cast<std::int32_t>(0));
    if (!ok) fail_write(path, "/", "cannot write the root attributes");

    h5::Id pan = h5::group(H5Gcreate2(f, "/pan", H5P_DEFAULT, h5::untimed(H5P_GROUP_CREATE).get(), H5P_DEFAULT));
    if (!pan || !h5::write_attr(pan.get(), "radius_m", h.pan_radius_m) ||
        !h5::write_attr(pan.get(), "wall_height_m", h.wall_height_m)) {
      fail_write(path, "/pan", "cannot write the pan attributes");
    }

    h5::Id topo = h5::group(H5Gcreate2(f, "/topology", H5P_DEFAULT, h5::untimed(H5P_GROUP_CREATE).get(), H5P_DEFAULT));
    const int strands = static_cast<int>(h.strand_offsets.size()) - 1;
    const std::vector<std::int32_t> connectivity = polyline_connectivity(h.strand_offsets);
    if (!topo ||
        !write_1d(topo.get(), "strand_offsets", H5T_STD_I32LE, H5T_NATIVE_INT32, h.strand_offsets.data(),
                  h.strand_offsets.size()) ||
        !write_1d(topo.get(), "diameter_m", H5T_IEEE_F32LE, H5T_NATIVE_FLOAT, h.diameter_m.data(),
                  h.diameter_m.size()) ||
        !write_connectivity(topo.get(), h.strand_offsets, connectivity) ||
        strands < 0) {
      fail_write(path, "/topology", "cannot write the topology");
    }

    h5::Id frames_g =
        h5::group(H5Gcreate2(f, "/frames", H5P_DEFAULT, h5::untimed(H5P_GROUP_CREATE).get(), H5P_DEFAULT));
    h5::Id stats_g =
        h5::group(H5Gcreate2(f, "/frames/stats", H5P_DEFAULT, h5::untimed(H5P_GROUP_CREATE).get(), H5P_DEFAULT));
    if (!frames_g || !stats_g) fail_write(path, "/frames", "cannot create the frame groups");
    const auto P = static_cast<hsize_t>(h.mass_count());
    const auto T = static_cast<hsize_t>(h.tool_count);
    const hid_t fg = frames_g.get();
    const hid_t sg = stats_g.get();
    time = create_frames_dataset(fg, "time_s", H5T_IEEE_F64LE, {}, 256, false);
    positions = create_frames_dataset(fg, "positions", H5T_IEEE_F32LE, {P, 3}, 1, true);
    tools = create_frames_dataset(fg, "tools", H5T_IEEE_F32LE, {T, 3}, 64, false);
    centroid = create_frames_dataset(fg, "centroid", H5T_IEEE_F32LE, {3}, 256, false);
    pan_pose = create_frames_dataset(fg, "pan_pose", H5T_IEEE_F64LE, {7}, 256, false);
    contacts = create_frames_dataset(sg, "contacts", H5T_STD_I32LE, {}, 256, false);
    kinetic_energy = create_frames_dataset(sg, "kinetic_energy", H5T_IEEE_F64LE, {}, 256, false);
    max_strain = create_frames_dataset(sg, "max_strain", H5T_IEEE_F32LE, {}, 256, false);
    interpenetrations = create_frames_dataset(sg, "interpenetrations", H5T_STD_I32LE, {}, 256, false);
    if (!time || !positions || !tools || !centroid || !pan_pose || !contacts || !kinetic_energy || !max_strain ||
        !interpenetrations) {
      fail_write(path, "/frames", "cannot create the frame datasets");
    }
    ok = h5::write_attr(time.get(), "units", std::string("s")) &&
         h5::write_attr(positions.get(), "units", std::string("m")) &&
         h5::write_attr(tools.get(), "units", std::string("m")) &&
         h5::write_attr(tools.get(), "radius_m", h.tool_radius_m) &&
         h5::write_attr(centroid.get(), "units", std::string("m")) &&
         h5::write_attr(pan_pose.get(), "layout", std::string("x_m y_m z_m qw qx qy qz")) &&
         h5::write_attr(kinetic_energy.get(), "units", std::string("J"));
    if (!ok) fail_write(path, "/frames", "cannot write the frame dataset attributes");
  }
};

ClipWriter::ClipWriter(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ClipWriter::ClipWriter(ClipWriter&&) noexcept = default;
ClipWriter& ClipWriter::operator=(ClipWriter&&) noexcept = default;
ClipWriter::~ClipWriter() {
  if (impl_) {
    try {
      close();
    } catch (...) {  // a destructor must not throw; close() errors were reported by an explicit close
    }
  }
}

ClipWriter ClipWriter::create(const std::filesystem::path& path, const ClipHeader& header) {
  h5::silence_errors();
  auto impl = std::make_unique<Impl>();
  impl->path = path;
  impl->header = header;
  // A resume killed before its copy replaced the partial leaves the copy; a new bake owns both.
  std::error_code ec;
  std::filesystem::remove(std::filesystem::path(path.string() + ".resume"), ec);
  impl->file = h5::file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
  if (!impl->file) fail_write(path, "", "cannot create the HDF5 file");
  impl->create_layout();
  return ClipWriter(std::move(impl));
}

const ClipHeader& ClipWriter::header() const { return impl_->header; }
std::int64_t ClipWriter::frame_count() const { return impl_->frames; }
const std::optional<Checkpoint>& ClipWriter::resumed_checkpoint() const { return impl_->resumed; }

void ClipWriter::append(const FrameRecord& fr) { impl_->append(fr); }

void ClipWriter::Impl::append(const FrameRecord& fr) {
  Impl& m = *this;
  const auto P = static_cast<std::size_t>(m.header.mass_count());
  const auto T = static_cast<std::size_t>(m.header.tool_count);
  if (fr.positions.size() != P * 3 || fr.tools.size() != T * 3) {
    throw UserError(ExitCode::kRuntime, Diagnostic{m.path.string(), 0, 0, "/frames",
                                                   "frame has the wrong number of masses or tools", ""});
  }
  const std::int64_t f = m.frames;
  const bool ok = write_row(m.time.get(), H5T_NATIVE_DOUBLE, f, &fr.time_s) &&
                  write_row(m.positions.get(), H5T_NATIVE_FLOAT, f, fr.positions.data()) &&
                  write_row(m.tools.get(), H5T_NATIVE_FLOAT, f, fr.tools.data()) &&
                  write_row(m.centroid.get(), H5T_NATIVE_FLOAT, f, fr.centroid.data()) &&
                  write_row(m.pan_pose.get(), H5T_NATIVE_DOUBLE, f, fr.pan_pose.data()) &&
                  write_row(m.contacts.get(), H5T_NATIVE_INT32, f, &fr.contacts) &&
                  write_row(m.kinetic_energy.get(), H5T_NATIVE_DOUBLE, f, &fr.kinetic_energy) &&
                  write_row(m.max_strain.get(), H5T_NATIVE_FLOAT, f, &fr.max_strain) &&
                  write_row(m.interpenetrations.get(), H5T_NATIVE_INT32, f, &fr.interpenetrations);
  if (!ok) fail_write(m.path, "/frames", "cannot append frame " + std::to_string(f));
  m.frames = f + 1;
}

void ClipWriter::close() {
  if (!impl_ || !impl_->file) return;
  Impl& m = *impl_;
  const bool flushed = H5Fflush(m.file.get(), H5F_SCOPE_GLOBAL) >= 0;
  for (h5::Id* id : {&m.time, &m.positions, &m.tools, &m.centroid, &m.pan_pose, &m.contacts, &m.kinetic_energy, &m.max_strain,
                     &m.interpenetrations}) {
    id->reset();
  }
  const bool closed = H5Fclose(m.file.release()) >= 0;
  if (!m.replaces.empty()) {  // a replayed copy with nothing past its partial's last checkpoint
    std::error_code ec;
    std::filesystem::remove(m.path, ec);
    m.path = std::exchange(m.replaces, {});
  }
  if (!flushed || !closed) fail_write(m.path, "", "cannot flush the file to disk");
}

void ClipWriter::write_checkpoint(const Checkpoint& cp) {
  Impl& m = *impl_;
  if (cp.frame_count != m.frames) {
    throw UserError(ExitCode::kRuntime, Diagnostic{m.path.string(), 0, 0, "/checkpoint",
                                                   "checkpoint frame count does not match the frames written", ""});
  }
  m.store_checkpoint(cp.fields, cp.frame_count);
  // On disk, not only in the page cache: a power cut after this still resumes from here.
  std::string error;
  if (!sync_to_disk(m.path, error)) fail_write(m.path, "/checkpoint", "cannot flush the checkpoint to disk: " + error);
  m.take_the_partials_place();
}

void ClipWriter::Impl::store_checkpoint(const std::vector<CheckpointField>& fields, std::int64_t frame_count) {
  Impl& m = *this;
  const hid_t f = m.file.get();
  h5::Id g;
  if (H5Lexists(f, "/checkpoint", H5P_DEFAULT) > 0) {
    g = h5::group(H5Gopen2(f, "/checkpoint", H5P_DEFAULT));
  } else {
    // Fields keep their creation order, so a resumed bake creates them again in the same order.
    h5::Id gcpl = h5::untimed(H5P_GROUP_CREATE);
    H5Pset_link_creation_order(gcpl.get(), H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED);
    g = h5::group(H5Gcreate2(f, "/checkpoint", H5P_DEFAULT, gcpl.get(), H5P_DEFAULT));
  }
  if (!g) fail_write(m.path, "/checkpoint", "cannot create the checkpoint group");
  // Mark the checkpoint invalid while its fields change, so a crash mid-way is never resumed from.
  if (!h5::write_attr(g.get(), "frame_count", static_cast<std::int64_t>(-1))) {
    fail_write(m.path, "/checkpoint", "cannot write the checkpoint");
  }
  for (const CheckpointField& field : fields) {
    const bool is_u64 = !field.u64.empty() || field.f64.empty();
    const std::size_t n = is_u64 ? field.u64.size() : field.f64.size();
    const int cols = field.columns > 1 && n % static_cast<std::size_t>(field.columns) == 0 ? field.columns : 1;
    const hsize_t d[2] = {n / static_cast<std::size_t>(cols), static_cast<hsize_t>(cols)};
    const int rank = cols > 1 ? 2 : 1;
    const hid_t file_type = is_u64 ? H5T_STD_U64LE : H5T_IEEE_F64LE;
    const hid_t mem_type = is_u64 ? H5T_NATIVE_UINT64 : H5T_NATIVE_DOUBLE;
    const void* data = is_u64 ? static_cast<const void*>(field.u64.data()) : static_cast<const void*>(field.f64.data());
    h5::Id ds;
    if (H5Lexists(g.get(), field.name.c_str(), H5P_DEFAULT) > 0) {
      ds = h5::dataset(H5Dopen2(g.get(), field.name.c_str(), H5P_DEFAULT));
      std::vector<hsize_t> have = ds ? h5::dims(ds.get()) : std::vector<hsize_t>{};
      if (have != std::vector<hsize_t>(d, d + rank)) {  // shapes never change in one bake; be safe anyway
        ds.reset();
        H5Ldelete(g.get(), field.name.c_str(), H5P_DEFAULT);
      }
    }
    if (!ds) {
      h5::Id sp = h5::space(H5Screate_simple(rank, d, nullptr));
      ds = h5::dataset(H5Dcreate2(g.get(), field.name.c_str(), file_type, sp.get(), H5P_DEFAULT,
                                  h5::untimed(H5P_DATASET_CREATE).get(), H5P_DEFAULT));
    }
    if (!ds || (n > 0 && H5Dwrite(ds.get(), mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0)) {
      fail_write(m.path, "/checkpoint/" + field.name, "cannot write the checkpoint field");
    }
  }
  if (!h5::write_attr(g.get(), "frame_count", frame_count) || H5Fflush(f, H5F_SCOPE_GLOBAL) < 0) {
    fail_write(m.path, "/checkpoint", "cannot write the checkpoint");
  }
}

namespace {

[[noreturn]] void fail_resume(const std::filesystem::path& path, const std::string& where, const std::string& what) {
  h5::last_error();  // clear
  throw UserError(ExitCode::kBadInput,
                  Diagnostic{path.string(), 0, 0, where, what, "delete it and bake again without --resume"});
}

Checkpoint read_checkpoint_group(const std::filesystem::path& path, hid_t file) {
  if (H5Lexists(file, "/checkpoint", H5P_DEFAULT) <= 0) {
    fail_resume(path, "/checkpoint", "the partial clip has no checkpoint yet");
  }
  h5::Id g = h5::group(H5Gopen2(file, "/checkpoint", H5P_DEFAULT));
  const std::optional<std::int64_t> frames = g ? h5::read_attr_int(g.get(), "frame_count") : std::nullopt;
  if (!frames || *frames < 0) fail_resume(path, "/checkpoint", "the last checkpoint was not completely written");
  Checkpoint cp;
  cp.frame_count = *frames;
  H5G_info_t info{};
  if (H5Gget_info(g.get(), &info) < 0) fail_resume(path, "/checkpoint", "cannot list the checkpoint fields");
  // In the simulator's order where the file tracks it; clips of older bakes list names alphabetically.
  const h5::Id gcpl = h5::plist(H5Gget_create_plist(g.get()));
  unsigned order_flags = 0;
  const H5_index_t index =
      gcpl && H5Pget_link_creation_order(gcpl.get(), &order_flags) >= 0 && (order_flags & H5P_CRT_ORDER_INDEXED) != 0
          ? H5_INDEX_CRT_ORDER
          : H5_INDEX_NAME;
  for (hsize_t i = 0; i < info.nlinks; ++i) {
    const ssize_t len = H5Lget_name_by_idx(g.get(), ".", index, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
    if (len < 0) fail_resume(path, "/checkpoint", "cannot list the checkpoint fields");
    std::string name(static_cast<std::size_t>(len) + 1, '\0');
    H5Lget_name_by_idx(g.get(), ".", index, H5_ITER_INC, i, name.data(), name.size(), H5P_DEFAULT);
    name.resize(static_cast<std::size_t>(len));
    h5::Id ds = h5::dataset(H5Dopen2(g.get(), name.c_str(), H5P_DEFAULT));
    if (!ds) fail_resume(path, "/checkpoint/" + name, "cannot open the checkpoint field");
    const std::vector<hsize_t> d = h5::dims(ds.get());
    std::size_t n = 1;
    for (hsize_t x : d) n *= static_cast<std::size_t>(x);
    h5::Id t = h5::type(H5Dget_type(ds.get()));
    CheckpointField field;
    field.name = name;
    field.columns = d.size() == 2 ? static_cast<int>(d[1]) : 1;
    herr_t rc = 0;
    if (H5Tget_class(t.get()) == H5T_INTEGER) {
      field.u64.resize(n);
      if (n > 0) rc = H5Dread(ds.get(), H5T_NATIVE_UINT64, H5S_ALL, H5S_ALL, H5P_DEFAULT, field.u64.data());
    } else {
      field.f64.resize(n);
      if (n > 0) rc = H5Dread(ds.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, field.f64.data());
    }
    if (rc < 0) fail_resume(path, "/checkpoint/" + name, "cannot read the checkpoint field");
    cp.fields.push_back(std::move(field));
  }
  return cp;
}

/// Opens an unfinished clip read-only with its /frames datasets, checking it is one.
std::unique_ptr<ClipWriter::Impl> open_partial(const std::filesystem::path& path) {
  h5::silence_errors();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) fail_resume(path, "", "there is no partial clip to resume");
  if (H5Fis_hdf5(path.c_str()) <= 0) fail_resume(path, "", "the partial clip is not an HDF5 file");
  auto impl = std::make_unique<ClipWriter::Impl>();
  impl->path = path;
  impl->file = h5::file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  if (!impl->file) fail_resume(path, "", "cannot open the partial clip (it may be damaged): " + h5::last_error());
  const hid_t f = impl->file.get();
  if (h5::read_attr_string(f, "format").value_or("") != kFormat) fail_resume(path, "/", "not a noodlepan clip");
  if (h5::read_attr_int(f, "complete").value_or(0) != 0) fail_resume(path, "/", "the clip is already complete");
  impl->open_frame_datasets();
  return impl;
}

/// The topology half of a partial clip's header: strand offsets, diameters, tool count.
void read_partial_topology(const ClipWriter::Impl& m, ClipHeader& h) {
  const std::filesystem::path& path = m.path;
  const hid_t f = m.file.get();
  const std::vector<hsize_t> pd = h5::dims(m.positions.get());
  const std::vector<hsize_t> td = h5::dims(m.tools.get());
  h5::Id offsets = h5::dataset(H5Dopen2(f, "/topology/strand_offsets", H5P_DEFAULT));
  if (!offsets || pd.size() != 3 || td.size() != 3) fail_resume(path, "/topology", "the partial clip is damaged");
  const std::vector<hsize_t> od = h5::dims(offsets.get());
  h.strand_offsets.resize(od.empty() ? 0 : od[0]);
  if (h.strand_offsets.empty() ||
      H5Dread(offsets.get(), H5T_NATIVE_INT32, H5S_ALL, H5S_ALL, H5P_DEFAULT, h.strand_offsets.data()) < 0 ||
      h.strand_offsets.back() != static_cast<std::int32_t>(pd[1])) {
    fail_resume(path, "/topology/strand_offsets", "the partial clip is damaged");
  }
  h.tool_count = static_cast<int>(td[1]);
  h5::Id diameters = h5::dataset(H5Dopen2(f, "/topology/diameter_m", H5P_DEFAULT));
  h.diameter_m.resize(h.strand_offsets.size() - 1);
  if (!diameters || h5::dims(diameters.get()) != std::vector<hsize_t>{h.diameter_m.size()} ||
      (!h.diameter_m.empty() &&
       H5Dread(diameters.get(), H5T_NATIVE_FLOAT, H5S_ALL, H5S_ALL, H5P_DEFAULT, h.diameter_m.data()) < 0)) {
    fail_resume(path, "/topology/diameter_m", "the partial clip is damaged");
  }
}

PartialClip read_partial(const ClipWriter::Impl& m) {
  const hid_t f = m.file.get();
  PartialClip p;
  ClipHeader& h = p.header;
  h.generator = h5::read_attr_string(f, "generator").value_or("");
  h.scene_yaml = h5::read_attr_string(f, "scene_yaml").value_or("");
  h.seed = h5::read_attr_uint(f, "seed").value_or(0);
  h.fps = h5::read_attr_double(f, "fps").value_or(0.0);
  if (H5Lexists(f, "pan", H5P_DEFAULT) > 0) {
    h5::Id pan = h5::group(H5Gopen2(f, "/pan", H5P_DEFAULT));
    h.pan_radius_m = pan ? h5::read_attr_double(pan.get(), "radius_m").value_or(0.0) : 0.0;
    h.wall_height_m = pan ? h5::read_attr_double(pan.get(), "wall_height_m").value_or(0.0) : 0.0;
  }
  h.tool_radius_m = h5::read_attr_double(m.tools.get(), "radius_m").value_or(0.0);
  p.checkpoint = read_checkpoint_group(m.path, f);
  for (const h5::Id* id : {&m.time, &m.positions, &m.tools, &m.centroid, &m.pan_pose, &m.contacts, &m.kinetic_energy,
                           &m.max_strain, &m.interpenetrations}) {
    const std::vector<hsize_t> d = h5::dims(id->get());
    if (d.empty() || static_cast<std::int64_t>(d[0]) < p.checkpoint.frame_count) {
      fail_resume(m.path, "/frames", "the partial clip holds fewer frames than its checkpoint");
    }
  }
  read_partial_topology(m, h);
  return p;
}

/// Reads frame `f` of the partial clip `from` into `r`, whose spans point at `positions`/`tools`.
void read_frame(const ClipWriter::Impl& from, std::int64_t f, FrameRecord& r, std::vector<float>& positions,
                std::vector<float>& tools) {
  const bool ok = read_row(from.time.get(), H5T_NATIVE_DOUBLE, f, &r.time_s) &&
                  read_row(from.positions.get(), H5T_NATIVE_FLOAT, f, positions.data()) &&
                  read_row(from.tools.get(), H5T_NATIVE_FLOAT, f, tools.data()) &&
                  read_row(from.centroid.get(), H5T_NATIVE_FLOAT, f, r.centroid.data()) &&
                  read_row(from.pan_pose.get(), H5T_NATIVE_DOUBLE, f, r.pan_pose.data()) &&
                  read_row(from.contacts.get(), H5T_NATIVE_INT32, f, &r.contacts) &&
                  read_row(from.kinetic_energy.get(), H5T_NATIVE_DOUBLE, f, &r.kinetic_energy) &&
                  read_row(from.max_strain.get(), H5T_NATIVE_FLOAT, f, &r.max_strain) &&
                  read_row(from.interpenetrations.get(), H5T_NATIVE_INT32, f, &r.interpenetrations);
  if (!ok) fail_resume(from.path, "/frames", "cannot read frame " + std::to_string(f) + " of the partial clip");
}

}  // namespace

PartialClip read_partial_clip(const std::filesystem::path& path) { return read_partial(*open_partial(path)); }

ClipWriter ClipWriter::resume(const std::filesystem::path& path,
                              const std::function<bool(std::int64_t frames)>& checkpoint_after) {
  const std::unique_ptr<Impl> from = open_partial(path);
  PartialClip p = read_partial(*from);
  std::filesystem::path rebuilt = path;
  rebuilt += ".resume";
  ClipWriter w = create(rebuilt, p.header);
  try {
    w.impl_->replay(*from, p.checkpoint, checkpoint_after);
  } catch (...) {
    w.close();
    std::error_code ec;
    std::filesystem::remove(rebuilt, ec);
    throw;
  }
  w.impl_->resumed = std::move(p.checkpoint);
  return w;
}

void ClipWriter::Impl::replay(const Impl& from, const Checkpoint& cp,
                              const std::function<bool(std::int64_t frames)>& checkpoint_after) {
  std::vector<float> position_rows(static_cast<std::size_t>(header.mass_count()) * 3);
  std::vector<float> tool_rows(static_cast<std::size_t>(header.tool_count) * 3);
  FrameRecord r;
  r.positions = position_rows;
  r.tools = tool_rows;
  for (std::int64_t f = 0; f < cp.frame_count; ++f) {
    read_frame(from, f, r, position_rows, tool_rows);
    append(r);
    // The fields' values are the last checkpoint's; what matters is that HDF5 allocates and
    // flushes at the same frames as the bake that wrote them.
    if (checkpoint_after(frames)) store_checkpoint(cp.fields, frames);
  }
  replaces = from.path;
}

void ClipWriter::Impl::take_the_partials_place() {
  if (replaces.empty()) return;
  std::error_code ec;
  std::filesystem::rename(path, replaces, ec);
  if (ec) fail_write(path, "", "cannot replace the partial clip " + replaces.string() + ": " + ec.message());
  path = std::exchange(replaces, {});
}

void ClipWriter::finalize() {
  Impl& m = *impl_;
  const hid_t f = m.file.get();
  const auto P = static_cast<hsize_t>(m.header.mass_count());
  // /frames/by_index/NNNNNN: one [P, 3] virtual dataset per frame, a plain view of one row of
  // /frames/positions, so XDMF readers that ignore hyperslabs can read each frame directly.
  if (H5Lexists(f, "/frames/by_index", H5P_DEFAULT) > 0) H5Ldelete(f, "/frames/by_index", H5P_DEFAULT);
  h5::Id g =
      h5::group(H5Gcreate2(f, "/frames/by_index", H5P_DEFAULT, h5::untimed(H5P_GROUP_CREATE).get(), H5P_DEFAULT));
  if (!g) fail_write(m.path, "/frames/by_index", "cannot create the per-frame views");
  const hsize_t vdims[2] = {P, 3};
  const hsize_t sdims[3] = {static_cast<hsize_t>(m.frames), P, 3};
  h5::Id vspace = h5::space(H5Screate_simple(2, vdims, nullptr));
  h5::Id sspace = h5::space(H5Screate_simple(3, sdims, nullptr));
  for (std::int64_t i = 0; i < m.frames; ++i) {
    const hsize_t start[3] = {static_cast<hsize_t>(i), 0, 0};
    const hsize_t count[3] = {1, P, 3};
    h5::Id dcpl = h5::untimed(H5P_DATASET_CREATE);
    char name[32];
    std::snprintf(name, sizeof name, "%06lld", static_cast<long long>(i));
    const bool ok = H5Sselect_hyperslab(sspace.get(), H5S_SELECT_SET, start, nullptr, count, nullptr) >= 0 &&
                    H5Pset_virtual(dcpl.get(), vspace.get(), ".", "/frames/positions", sspace.get()) >= 0;
    h5::Id ds = ok ? h5::dataset(H5Dcreate2(g.get(), name, H5T_IEEE_F32LE, vspace.get(), H5P_DEFAULT, dcpl.get(),
                                            H5P_DEFAULT))
                   : h5::Id();
    if (!ds) fail_write(m.path, std::string("/frames/by_index/") + name, "cannot create the per-frame view");
  }
  if (!h5::write_attr(f, "complete", static_cast<std::int32_t>(1))) {
    fail_write(m.path, "/", "cannot mark the clip complete");
  }
  g.reset();
  m.take_the_partials_place();
  close();
}

}  // namespace np::clip
