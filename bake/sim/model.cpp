// compile_model and the Model accessors of model.hpp, plus Scratch and the state utilities.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>

#include "bake/sim/model_data.hpp"
#include "bake/sim/scratch_data.hpp"

namespace np::sim {
namespace {

// XPBD stiffness s in (0, 1] maps to compliance alpha = (1/s - 1) tau^2 / m (spec.hpp).
constexpr double kXpbdTau = 1e-3;

double xpbd_compliance(double s, double mass) {
  if (s >= 1.0) return 0.0;
  const double sc = std::max(s, 1e-9);
  return (1.0 / sc - 1.0) * kXpbdTau * kXpbdTau / mass;
}

}  // namespace

std::shared_ptr<const Model> compile_model(const ModelSpec& spec) {
  auto m = std::make_shared<Model>();
  m->spec = spec;
  const NoodleSpec& ns = spec.noodles;
  const int n = std::max(ns.masses_per_noodle, 2);
  m->strands = std::max(ns.count, 0);
  m->masses = m->strands * n;
  m->segments = m->strands * (n - 1);
  m->tools = static_cast<int>(spec.tools.size());

  m->strand_offsets.resize(uz(m->strands) + 1);
  m->segment_offsets.resize(uz(m->strands) + 1);
  for (int s = 0; s <= m->strands; ++s) {
    m->strand_offsets[uz(s)] = s * n;
    m->segment_offsets[uz(s)] = s * (n - 1);
  }
  const double l0 = ns.length_m / (n - 1);
  m->seg_mass.resize(uz(m->segments));
  m->seg_strand.resize(uz(m->segments));
  m->rest_length_m.assign(uz(m->segments), l0);
  m->bend_rest_m.assign(uz(m->segments), 2.0 * l0);  // cooked noodles rest straight
  for (int s = 0; s < m->strands; ++s) {
    for (int k = 0; k < n - 1; ++k) {
      const int g = s * (n - 1) + k;
      m->seg_mass[uz(g)] = s * n + k;
      m->seg_strand[uz(g)] = s;
    }
  }

  m->mass_kg = ns.mass_kg / n;
  m->inv_mass = 1.0 / m->mass_kg;
  m->gravity = Eigen::Vector3d(0.0, 0.0, -spec.solver.gravity_m_s2);
  m->noodle_radius_m = 0.5 * ns.diameter_m;
  m->contact_distance_m = spec.contact.distance_m > 0.0 ? spec.contact.distance_m : ns.diameter_m;

  m->dt_s = spec.solver.dt_s;
  m->substeps = std::max(spec.solver.substeps, 1);
  m->h_s = m->dt_s / m->substeps;
  m->iterations = std::max(spec.solver.iterations, 1);
  m->steps_per_frame = std::max(1, static_cast<int>(std::lround(1.0 / (spec.fps * m->dt_s))));

  // Force integrators: stiffness in N/m; damping is a ratio of the two-mass spring's critical
  // damping 2 sqrt(k m / 2).
  m->k_stretch_n_m = ns.stretch_stiffness;
  m->k_bend_n_m = ns.bend_stiffness;
  m->c_stretch_ns_m = ns.damping * 2.0 * std::sqrt(std::max(ns.stretch_stiffness, 0.0) * m->mass_kg * 0.5);
  m->c_bend_ns_m = ns.damping * 2.0 * std::sqrt(std::max(ns.bend_stiffness, 0.0) * m->mass_kg * 0.5);
  // XPBD: stiffness as a fraction in (0, 1]; damping removes this fraction per tau of the
  // relative velocity along each link.
  m->alpha_stretch_m_n = xpbd_compliance(ns.stretch_stiffness, m->mass_kg);
  m->alpha_bend_m_n = xpbd_compliance(ns.bend_stiffness, m->mass_kg);
  m->xpbd_damping = 1.0 - std::exp(-std::max(ns.damping, 0.0) * m->h_s / kXpbdTau);

  m->grid_cell_m = l0 + 2.0 * m->contact_distance_m;  // about one grown segment box (measured best)
  return m;
}

const std::vector<std::int32_t>& strand_offsets(const Model& model) { return model.strand_offsets; }
int mass_count(const Model& model) { return model.masses; }
int tool_count(const Model& model) { return model.tools; }
double step_dt_s(const Model& model) { return model.dt_s; }
double contact_distance_m(const Model& model) { return model.contact_distance_m; }
int steps_per_frame(const Model& model) { return model.steps_per_frame; }

double stable_dt_estimate_s(const Model& model) {
  const double m = model.mass_kg;
  const double zeta = std::max(model.spec.noodles.damping, 0.0);
  switch (model.spec.solver.integrator) {
    case Integrator::kExplicitEuler:
    case Integrator::kSymplecticEuler: {
      // Highest chain mode: omega = 2 sqrt(k_eff / m), bend links adding to the stretch ones.
      const double k = std::max(model.k_stretch_n_m, 0.0) + 4.0 * std::max(model.k_bend_n_m, 0.0);
      const double omega = 2.0 * std::sqrt(std::max(k, 1e-12) / m);
      // Symplectic Euler: h < 2/omega. Explicit Euler: |1 + h mu| < 1 needs h < 2 zeta / omega
      // (undamped it is never stable; 0.01 stands in for a hint). Half of each, for margin.
      const double h = model.spec.solver.integrator == Integrator::kSymplecticEuler
                           ? 1.0 / omega
                           : std::max(zeta, 0.01) / omega;
      return h * model.substeps;
    }
    case Integrator::kXpbd: {
      // Unconditionally stable; the limit is contact resolution: a mass falling from the drop
      // height plus the wall should move at most D/2 per substep.
      const double fall = model.spec.placement.drop_height_m + model.spec.pan.wall_height_m;
      const double v = std::sqrt(2.0 * std::max(model.spec.solver.gravity_m_s2, 1e-9) * std::max(fall, 1e-6));
      return 0.5 * model.contact_distance_m / v * model.substeps;
    }
  }
  return model.dt_s;
}

Scratch::Impl::Impl(const Model& model, int threads) : pool(threads), schedule(model) {
  const auto P = static_cast<Eigen::Index>(model.masses);
  const auto G = uz(model.segments);
  x_prev.resize(3, P);
  x_pred.resize(3, P);
  force.resize(3, P);
  tool_prev.resize(3, model.tools);
  tool_foot.resize(3, model.tools);
  tool_axis_prev.resize(3, model.tools);
  tool_axis.resize(3, model.tools);
  tool_sweep.resize(uz(model.tools));
  tool_segments.reserve(G);
  near_tool.assign(G, 0);
  touched.assign(uz(P), 0);
  held_n = Eigen::Matrix3Xd::Zero(3, P);
  held_flag.assign(uz(P), 0);
  held.reserve(uz(P));
  reach.assign(G, 0.0);
  // Reserved for piles as dense as the 1000 x 40 benchmark's at its densest, with room to spare;
  // a denser pile grows them (geometrically, so a few times at most) and then stays
  // allocation-free.
  constexpr std::size_t kPairsPerSegment = 24;
  constexpr std::size_t kContactsPerSegment = 12;
  contacts.reserve(kContactsPerSegment * G + 256);
  active.reserve(kContactsPerSegment * G + 256);
  contact_active.reserve(kContactsPerSegment * G + 256);
  mass_bin.assign(uz(P), 0);
  aabb.resize(G);
  grow.resize(G);
  sphere.resize(G);
  grid.range.resize(G);
  grid.max_cells = static_cast<std::int64_t>(std::max<std::size_t>(4 * G, 1 << 16));
  grid.cell_begin.resize(uz(grid.max_cells) + 1);
  grid.worker_cursor.assign(uz(pool.size()), std::vector<std::int32_t>(uz(grid.max_cells)));
  grid.chunk_pairs.reserve(G / 64 + 1);
  grid.entries.reserve(std::max<std::size_t>(12 * G, 1024));
  {
    // broadphase_grid_of lists fewer boxes than a full query; reserved alike.
    const std::size_t q = std::max<std::size_t>(12 * G, 1024) + GridScratch::kQueryPad;
    for (std::size_t k = 0; k < 3; ++k)
      grid.query.lo[k].reserve(q), grid.query.hi[k].reserve(q), grid.query.cell[k].reserve(q);
    grid.query.seg.reserve(q);
  }
  grid.oversize.reserve(G);
  workers.resize(uz(pool.size()));
  // Chunked phases (ThreadPool::run_chunks) let one worker take every chunk, hence whole-pile
  // reserves for the pair and contact lists; segments split in equal shares.
  const std::size_t T = uz(pool.size());
  for (auto& wb : workers) {
    wb.pairs.reserve(std::max<std::size_t>(kPairsPerSegment * G, 4096));
    wb.pairs_tmp.reserve(wb.pairs.capacity());
    wb.segments.reserve(G / T + 1);
    wb.contacts.reserve(std::max<std::size_t>(kContactsPerSegment * G, 4096));
    // XPBD lanes: 9 per mass (x, v, x_prev) and 8 per link (two directions, two multipliers).
    const auto per_noodle = static_cast<std::size_t>(model.strands > 0 ? model.masses / model.strands : 0);
    wb.xpbd_lanes.resize(17 * per_noodle);
    wb.tool_contacts.reserve(std::max<std::size_t>(G * uz(model.tools) / uz(pool.size()), 64));
  }
  pairs.reserve(kPairsPerSegment * G + 256);
  chunks.reserve(kPairsPerSegment * G / uz(kPairChunk) + 1);
  cache.ref.resize(G);
  cache.refresh.assign(G, 0);
  cache.refreshed.reserve(G);
  cache.fresh.reserve(kPairsPerSegment * G + 256);
  cache.merged.reserve(kPairsPerSegment * G + 256);
  cache.runs.reserve(uz(pool.size()) + 1);
  stat_pairs.reserve(kPairsPerSegment * G + 256);
  oversize_pairs.reserve(256);
}

Scratch::Scratch(const Model& model, int threads) : impl_(std::make_unique<Impl>(model, threads)) {}
Scratch::~Scratch() = default;

Eigen::Vector3d centroid(const State& state) {
  if (state.x.cols() == 0) return Eigen::Vector3d::Zero();
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (Eigen::Index i = 0; i < state.x.cols(); ++i) sum += state.x.col(i);  // fixed order
  return sum / static_cast<double>(state.x.cols());
}

std::uint64_t state_hash(const State& state) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  auto mix = [&h](const void* data, std::size_t bytes) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < bytes; ++i) {
      h ^= p[i];
      h *= 0x100000001b3ULL;
    }
  };
  for_each_field(state, [&](const char* name, auto span) {
    mix(name, std::strlen(name));
    mix(span.data(), span.size_bytes());
  });
  return h;
}

}  // namespace np::sim
