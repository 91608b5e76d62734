// Narrow phase: closest points (Lumelsky) of the step's candidate pairs and of segments near a
// tool, at the substep's start and at the predicted positions. Contacts are kept when they can
// touch during this substep: already within D, or closer than D plus how far their masses move.
// Normals come from the substep's start, so a contact holds even when the predicted positions
// have already passed through each other (a speculative contact: no tunnelling).
#include <algorithm>

#include <Eigen/Geometry>

#include "atlas/np_assert.hpp"
#include "bake/sim/segment_distance.hpp"
#include "bake/sim/step_phases.hpp"

namespace np::sim {
namespace {

inline double travel(const Scratch::Impl& w, const State& st, Eigen::Index i) {
  return std::max((st.x.col(i) - w.x_prev.col(i)).norm(), (st.x.col(i + 1) - w.x_prev.col(i + 1)).norm());
}

inline Eigen::Vector3d lerp(const Eigen::Matrix3Xd& x, Eigen::Index i, double s) {
  return (1.0 - s) * x.col(i) + s * x.col(i + 1);
}

inline Eigen::Vector3d safe_normal(const Eigen::Vector3d& delta, double dist, const Eigen::Vector3d& fallback) {
  if (dist > 1e-12) return delta / dist;
  const double f = fallback.norm();
  return f > 1e-12 ? Eigen::Vector3d(fallback / f) : Eigen::Vector3d::UnitZ();
}

}  // namespace

void narrow_phase(const Model& m, const State& st, Scratch::Impl& w) {
  const double D = m.contact_distance_m;
  const bool thesis = m.spec.contact.model == ContactModel::kThesis;
  // Bounding spheres at the substep's start, grown by how far the segment moves in it.
  segment_spheres(m, w.x_prev, w, [&](std::int64_t, Eigen::Index i) { return travel(w, st, i); });
  for (auto& wb : w.workers) wb.contacts.clear();
  w.pool.run(static_cast<std::int64_t>(w.pairs.size()), [&](int worker, std::int64_t b, std::int64_t e) {
    auto& list = w.workers[uz(worker)].contacts;
    for (auto k = b; k < e; ++k) {
      const SegmentPair pr = w.pairs[uz(k)];
      if (spheres_apart(w, pr, 1.1 * D)) continue;
      const Eigen::Index ia = m.seg_mass[uz(pr.a)];
      const Eigen::Index ib = m.seg_mass[uz(pr.b)];
      const SegmentClosest c0 = closest_points(w.x_prev.col(ia), w.x_prev.col(ia + 1), w.x_prev.col(ib),
                                               w.x_prev.col(ib + 1));
      const double slack = travel(w, st, ia) + travel(w, st, ib) + 0.1 * D;
      if (c0.distance >= D + slack) continue;
      // The predicted distance d(t+dt) is needed by the thesis's tests, and as the normal's
      // fallback when the axes touch at the start; the impulse model skips it otherwise.
      SegmentClosest c1;
      c1.distance = c0.distance;
      c1.delta = c0.delta;
      if (thesis || c0.distance <= 1e-12)
        c1 = closest_points(st.x.col(ia), st.x.col(ia + 1), st.x.col(ib), st.x.col(ib + 1));
      if (thesis && c1.distance > D) continue;  // [3.5] needs d(t+dt) <= D
      Contact c;
      c.ia = static_cast<std::int32_t>(ia);
      c.ib = static_cast<std::int32_t>(ib);
      c.s = static_cast<float>(c0.s);
      c.t = static_cast<float>(c0.t);
      c.n = safe_normal(c0.delta, c0.distance, c1.delta).cast<float>();
      // [3.4] approaching and [3.5] within D, on the distances rounded to float (as kept).
      const auto d0 = static_cast<float>(c0.distance);
      const auto d1 = static_cast<float>(c1.distance);
      c.active = d1 < d0 && d1 <= D;
      list.push_back(c);
    }
  }, 512);

  tool_narrow_phase(m, st, w);
}

void contact_candidates(const Model& m, const State& st, Scratch::Impl& w, double dt_s) {
  const double D = m.contact_distance_m;
  // Contacts whose segments can travel more than a quarter segment against each other before
  // the next search have their closest points tracked (see impulse_positions).
  const double track_travel = 0.25 * (m.rest_length_m.empty() ? 0.0 : m.rest_length_m[0]) + 2.0 * reach_margin(m, dt_s);
  // A pair cache whose references are all the current positions (pair_cache.cpp) keeps only
  // the pairs within D + q_a + q_b (q: each segment's listed reach, w.cache.ref[g].reach).
  const bool compact = w.cache.compact;
  auto q = [&](std::int32_t g) { return w.cache.ref[uz(g)].reach; };
  const std::uint8_t* asleep = w.schedule.asleep.data();
  // Bounding spheres at the step's start, grown by the segments' reach.
  segment_spheres(m, st.x, w, [&](std::int64_t g, Eigen::Index) { return w.reach[uz(g)]; });
  for (auto& wb : w.workers) wb.contacts.clear(), wb.pairs.clear();
  const auto n = static_cast<std::int64_t>(w.pairs.size());
  w.chunks.resize(uz((n + kPairChunk - 1) / kPairChunk));
  // Chunks of pairs, taken by whichever worker is free; each chunk's output is found again by
  // its index (w.chunks), so the lists merge in pair order whatever ran where.
  w.pool.run_chunks(n, kPairChunk, [&](int worker, std::int64_t chunk, std::int64_t b, std::int64_t e) {
    auto& list = w.workers[uz(worker)].contacts;
    auto& listed = w.workers[uz(worker)].pairs;
    ChunkOut& out = w.chunks[uz(chunk)];
    out.worker = worker;
    out.contacts_begin = static_cast<std::int64_t>(list.size());
    out.pairs_begin = static_cast<std::int64_t>(listed.size());
    // The closest points of the chunk's pairs a batch at a time (closest_params_batch); each
    // pair is then kept or dropped in pair order. A pair whose spheres are D apart is no
    // contact; with `compact` it is still listed when its spheres are within D + q_a + q_b.
    closest_in_batches(b, e, [&](std::int64_t k, const double*& pa, const double*& pb) {
      const SegmentPair pr = w.pairs[uz(k)];
      const SegmentSphere& sa = w.sphere[uz(pr.a)];
      const SegmentSphere& sb = w.sphere[uz(pr.b)];
      if (spheres_apart(sa, sb, D) &&
          (!compact || spheres_apart(sa, sb, D + q(pr.a) + q(pr.b) - sa.reach - sb.reach)))
        return false;
      // Two resting noodles do not move against each other (rest.cpp): no contact, unless the
      // pair list is being compacted (it keeps the pair for when one wakes).
      if (!compact && (asleep[sa.mass] & asleep[sb.mass]) != 0) return false;
      pa = st.x.data() + 3 * sa.mass;
      pb = st.x.data() + 3 * sb.mass;
      return true;
    }, [&](std::int64_t k, const ClosestBatch& batch, int j) {
      const SegmentPair pr = w.pairs[uz(k)];
      const SegmentSphere& sa = w.sphere[uz(pr.a)];
      const SegmentSphere& sb = w.sphere[uz(pr.b)];
      if (spheres_apart(sa, sb, D)) {
        listed.push_back(pr);
        return;
      }
      const Eigen::Index ia = sa.mass;
      const Eigen::Index ib = sb.mass;
      const double d2 = batch.d2[j];
      const double reach = sa.reach + sb.reach;
      if (compact) {
        const double lim = D + q(pr.a) + q(pr.b);
        if (d2 < lim * lim) listed.push_back(pr);
        if ((asleep[ia] & asleep[ib]) != 0) return;
      }
      const double keep = D + reach;
      if (d2 >= keep * keep) return;
      const double dist = std::sqrt(d2);
      Contact c;
      c.ia = static_cast<std::int32_t>(ia);
      c.ib = static_cast<std::int32_t>(ib);
      c.s = static_cast<float>(batch.s[j]);
      c.t = static_cast<float>(batch.t[j]);
      Eigen::Vector3d n(batch.delta[0][j], batch.delta[1][j], batch.delta[2][j]);
      if (dist > 1e-12) {
        n /= dist;
      } else {
        // Axes that touch exactly: the normal of the two directions, else up.
        const Eigen::Vector3d da = st.x.col(ia + 1) - st.x.col(ia);
        const Eigen::Vector3d db = st.x.col(ib + 1) - st.x.col(ib);
        n = safe_normal(n, dist, da.cross(db));
      }
      c.n = n.cast<float>();
      c.tracked = reach > track_travel || (sa.near_tool | sb.near_tool) != 0;
      list.push_back(c);
    });
    out.contacts_end = static_cast<std::int64_t>(list.size());
    out.pairs_end = static_cast<std::int64_t>(listed.size());
  }, 512);
  if (compact) {
    // Concatenated in chunk order, the kept pairs stay sorted.
    w.pairs.clear();
    for (const ChunkOut& out : w.chunks) {
      const auto& listed = w.workers[uz(out.worker)].pairs;
      NP_ASSERT(out.pairs_begin <= out.pairs_end && uz(out.pairs_end) <= listed.size());
      w.pairs.insert(w.pairs.end(), listed.begin() + out.pairs_begin, listed.begin() + out.pairs_end);
    }
    w.cache.compact = false;
  }
  group_contacts(m, st, w);
}

void tool_candidates(const Model& m, const State& st, Scratch::Impl& w) {
  // Segments that can reach a tool this step: within the tool's sweep box grown by its radius,
  // D/2, and twice what the segment can travel in the step at its speed (plus g dt^2 and D).
  // Segments a segment length and D further out are still "near" (w.near_tool): a tool can
  // shove them through a neighbour within the step, so their noodle contacts are tracked.
  w.tool_segments.clear();
  std::fill(w.near_tool.begin(), w.near_tool.end(), std::uint8_t{0});
  if (m.tools == 0) return;
  tool_sweeps(m, st, w);
  const double D = m.contact_distance_m;
  const double dt = m.dt_s;
  const double base = 2.0 * m.gravity.norm() * dt * dt + D;
  const double near = (m.rest_length_m.empty() ? 0.0 : m.rest_length_m[0]) + D;
  for (auto& wb : w.workers) wb.segments.clear();
  w.pool.run(m.segments, [&](int worker, std::int64_t b, std::int64_t e) {
    auto& list = w.workers[uz(worker)].segments;
    for (auto g = b; g < e; ++g) {
      const Eigen::Index i = m.seg_mass[uz(g)];
      const double speed = std::sqrt(std::max(st.v.col(i).squaredNorm(), st.v.col(i + 1).squaredNorm()));
      const double margin = 2.0 * speed * dt + base;
      const double xlo = std::min(st.x(0, i), st.x(0, i + 1)), xhi = std::max(st.x(0, i), st.x(0, i + 1));
      const double ylo = std::min(st.x(1, i), st.x(1, i + 1)), yhi = std::max(st.x(1, i), st.x(1, i + 1));
      const double zlo = std::min(st.x(2, i), st.x(2, i + 1)), zhi = std::max(st.x(2, i), st.x(2, i + 1));
      bool candidate = w.full_tool_scan;  // tests: every segment
      for (int k = 0; k < m.tools; ++k) {
        const ToolSpec& ts = m.spec.tools[uz(k)];
        const double grow = ts.radius_m + 0.5 * D + margin;
        const auto& sw = w.tool_sweep[uz(k)];
        auto within = [&](double r) {
          return xlo <= sw[3] + r && xhi >= sw[0] - r && ylo <= sw[4] + r && yhi >= sw[1] - r && zlo <= sw[5] + r &&
                 zhi >= sw[2] - r;
        };
        if (within(grow + near)) {
          w.near_tool[uz(g)] = 1;
          candidate = candidate || within(grow);
        }
      }
      if (candidate) list.push_back(static_cast<std::int32_t>(g));
    }
  }, 512);
  for (const auto& wb : w.workers) w.tool_segments.insert(w.tool_segments.end(), wb.segments.begin(), wb.segments.end());
}

void tool_narrow_phase(const Model& m, const State& st, Scratch::Impl& w) {
  // Tools: axis segments from the foot along the axis (vertical for a pan at rest) against the
  // step's candidate segments.
  const double D = m.contact_distance_m;
  const bool thesis = m.spec.contact.model == ContactModel::kThesis;
  for (auto& wb : w.workers) wb.tool_contacts.clear();
  if (m.tools == 0) return;
  w.pool.run(static_cast<std::int64_t>(w.tool_segments.size()), [&](int worker, std::int64_t b, std::int64_t e) {
    auto& list = w.workers[uz(worker)].tool_contacts;
    for (auto q = b; q < e; ++q) {
      const std::int32_t g = w.tool_segments[uz(q)];
      const Eigen::Index i = m.seg_mass[uz(g)];
      for (int k = 0; k < m.tools; ++k) {
        const ToolSpec& ts = m.spec.tools[uz(k)];
        const double reach = ts.radius_m + 0.5 * D;
        const Eigen::Vector3d t0 = w.tool_prev.col(k);
        const Eigen::Vector3d t1 = w.tool_foot.col(k);
        const Eigen::Vector3d top0 = t0 + ts.height_m * w.tool_axis_prev.col(k);
        const Eigen::Vector3d top1 = t1 + ts.height_m * w.tool_axis.col(k);
        const double slack = travel(w, st, i) + std::max((t1 - t0).norm(), (top1 - top0).norm()) + 0.1 * D;
        // Cheap reject in z and in xy (from the axis's xy extent) before the closest points.
        const double zlo = std::min(w.x_prev(2, i), w.x_prev(2, i + 1));
        if (zlo > std::max(t0.z(), top0.z()) + reach + slack) continue;
        const Eigen::Vector2d mid = 0.5 * (w.x_prev.col(i) + w.x_prev.col(i + 1)).head<2>();
        const double half = 0.5 * (w.x_prev.col(i + 1) - w.x_prev.col(i)).head<2>().norm();
        const double lean = (top0 - t0).head<2>().norm();
        if ((mid - t0.head<2>()).norm() > half + lean + reach + slack) continue;
        const SegmentClosest c0 = closest_points(w.x_prev.col(i), w.x_prev.col(i + 1), t0, top0);
        if (c0.distance >= reach + slack) continue;
        const SegmentClosest c1 = closest_points(st.x.col(i), st.x.col(i + 1), t1, top1);
        if (thesis && c1.distance > reach) continue;
        ToolContact c;
        c.seg = static_cast<std::int32_t>(g);
        c.tool = k;
        c.s = c0.s;
        c.t = c0.t;
        c.n = safe_normal(c0.delta, c0.distance, c1.delta);
        c.d0 = c0.distance;
        c.d1 = c1.distance;
        const Eigen::Vector3d vt = ((t1 + c.t * (top1 - t1)) - (t0 + c.t * (top0 - t0))) / m.h_s;
        c.vn_pre = c.n.dot(lerp(st.v, i, c.s) - vt);
        list.push_back(c);
      }
    }
  }, 512);
}

}  // namespace np::sim
