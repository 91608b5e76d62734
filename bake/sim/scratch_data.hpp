#pragma once
/// \file scratch_data.hpp
/// Scratch::Impl: every buffer a step reuses, reserved up front so that `step` does not allocate
/// after warm-up, plus the worker pool. Internal to bake/sim and its tests.

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

#include "bake/sim/model.hpp"
#include "bake/sim/schedule.hpp"
#include "bake/sim/thread_pool.hpp"

namespace np::sim {

/// Axis-aligned box of one segment, m.
struct Aabb {
  std::array<double, 3> lo{};
  std::array<double, 3> hi{};
};

/// True when the boxes overlap (touching counts). Branch-free: in the broad phase the outcome
/// is unpredictable, and mispredictions dominated the query.
inline bool boxes_overlap(const Aabb& A, const Aabb& B) {
  return static_cast<bool>((A.lo[0] <= B.hi[0]) & (B.lo[0] <= A.hi[0]) & (A.lo[1] <= B.hi[1]) &
                           (B.lo[1] <= A.hi[1]) & (A.lo[2] <= B.hi[2]) & (B.lo[2] <= A.hi[2]));
}

/// A candidate pair of segments, a < b.
struct SegmentPair {
  std::int32_t a = 0;
  std::int32_t b = 0;
  friend bool operator==(const SegmentPair&, const SegmentPair&) = default;
  /// Pair order, by a then b: the order every pair list is kept in. One integer comparison
  /// (segment indices are never negative).
  friend bool operator<(const SegmentPair& p, const SegmentPair& q) { return p.key() < q.key(); }
  std::uint64_t key() const {
    return static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32 | static_cast<std::uint32_t>(b);
  }
};

/// A noodle-noodle contact: closest points where it was found. Compact (32 bytes, two to a
/// cache line): the solve streams hundreds of thousands of these every substep. Its segments
/// are named by their first masses (the solve's indices, one lookup less per visit). Floats
/// carry the points and the normal to ~1e-7 of a segment and of a unit vector, far below any
/// length the contact resolves.
struct Contact {
  std::int32_t ia = 0;    ///< first mass of segment a (its masses ia, ia + 1)
  std::int32_t ib = 0;    ///< first mass of segment b; segment a < segment b
  float s = 0.0f;         ///< barycentric parameter of the closest point on a
  float t = 0.0f;         ///< ... on b
  Eigen::Vector3f n = Eigen::Vector3f::Zero();  ///< unit normal from b to a where it was found
  /// Thesis model: tests [3.4] and [3.5] passed, the response acts on this contact. (The
  /// impulse model keeps its flags beside the contacts, Scratch::Impl::contact_active.)
  bool active = false;
  std::uint8_t pinned = 0;///< bits a0, a1, b0, b1: masses the floor holds against this contact
  std::uint8_t group = 0; ///< solve group (group_contacts)
  /// The segments can move a good part of a segment length against each other before the
  /// contact is found again: the position passes track its closest points (impulse model).
  bool tracked = false;
  Eigen::Vector3d normal() const { return n.cast<double>(); }
};
static_assert(sizeof(Contact) == 32);

/// An active noodle contact of the impulse model's current substep: a copy of the contact (its
/// pins set), its approach speed before the response, and where it is in Impl::contacts.
struct ActiveContact {
  Contact c;
  double vn_pre = 0.0;    ///< m/s, n . (v_a - v_b) before this substep's response
  std::int32_t k = 0;     ///< index in Impl::contacts
};

/// Solve groups of the impulse model's noodle contacts: kContactSlabs slabs of the pan along x
/// (contacts whose four masses lie in one slab), the kContactSlabs - 1 boundaries between them
/// (masses in two neighbouring slabs), and one group for the rest.
constexpr int kContactSlabs = 8;
constexpr int kContactGroups = 2 * kContactSlabs;

/// A noodle-tool contact of one substep (the tool has infinite mass, SPEC A5).
struct ToolContact {
  std::int32_t seg = 0;
  std::int32_t tool = 0;
  double s = 0.0;         ///< barycentric parameter on the noodle segment
  double t = 0.0;         ///< parameter along the tool axis, 0 = foot, 1 = top
  Eigen::Vector3d n;      ///< unit normal from the tool axis to the segment
  double d0 = 0.0;        ///< m, distance at the substep's start
  double d1 = 0.0;        ///< m, distance at the predicted positions
  double vn_pre = 0.0;    ///< m/s, normal relative velocity before the response
  bool active = false;
};

/// One segment listed in one grid cell: its box and lower cell inline, so that a query reads
/// a cell's entries in one sweep.
struct CellEntry {
  Aabb box;
  std::int32_t seg = 0;
  std::array<std::int32_t, 3> lo{};  ///< the segment's lower cell
};

/// One segment as a pass over pairs reads it (segment_spheres), in one cache line (a pair's
/// second segment is read at random): a bounding sphere at the positions the pass works on, and
/// the segment's first mass, contact reach (Impl::reach) and tool flag (Impl::near_tool).
struct alignas(64) SegmentSphere {
  std::array<double, 3> c{};  ///< m, midpoint
  double r = 0.0;             ///< m, half the length plus the pass's extra
  double reach = 0.0;         ///< m
  std::int32_t mass = 0;      ///< first mass (masses mass, mass + 1)
  std::uint8_t near_tool = 0;
};

/// Dense uniform-grid buffers (broadphase_grid), rebuilt for each query.
struct GridScratch {
  std::vector<std::array<std::int32_t, 6>> range;  ///< [G] cell range lo xyz, hi xyz (inclusive)
  std::vector<std::int32_t> cell_begin;            ///< [cells+1] first entry of each cell
  std::vector<std::vector<std::int32_t>> worker_cursor;  ///< [threads][cells] counts, then cursors
  std::vector<CellEntry> entries;                  ///< [E] broadphase_grid: grouped by cell,
                                                   ///< ascending segments
  /// broadphase_grid_of: the queries' entries as columns (four are tested at once), grouped by
  /// cell and ascending within a cell, each column kQueryPad longer than the entries (the last
  /// four of a cell load whole).
  struct QueryColumns {
    std::array<std::vector<double>, 3> lo, hi;     ///< box corners
    std::array<std::vector<std::int32_t>, 3> cell; ///< the segment's lower cell
    std::vector<std::int32_t> seg;
  } query;
  static constexpr std::size_t kQueryPad = 4;
  std::vector<std::int32_t> oversize;              ///< segments too large or non-finite for cells
  struct ChunkPairs {
    int worker = 0;
    std::int64_t begin = 0, end = 0;  ///< the chunk's pairs in that worker's list
  };
  std::vector<ChunkPairs> chunk_pairs;             ///< [chunks of 64 segments]
  std::array<double, 3> origin{};                  ///< m, lower corner of cell (0, 0, 0)
  std::array<std::int32_t, 3> dims{};              ///< cells per axis
  double inv_cell = 0.0;                           ///< 1/m
  std::int64_t max_cells = 0;                      ///< capacity of cell_begin - 1
};

/// The impulse model's candidate pairs, kept from query to query (pair_cache.cpp): a neighbour
/// list with a skin, refreshed one segment at a time. Each segment has reference ends (where it
/// was when last refreshed) and a reach q (its contact reach then, plus the skin); every pair not
/// in the list has reference axes at least D + q_a + q_b apart.
struct PairCache {
  /// A segment as last refreshed, in one cache line (the filter of fresh pairs reads both
  /// segments' at random).
  struct alignas(64) Ref {
    std::array<double, 6> ends{};  ///< m, its two ends
    double reach = 0.0;            ///< m, q: its contact reach then + the skin
    double half = 0.0;             ///< m, half its length then
  };
  std::vector<Ref> ref;                    ///< [G]
  std::vector<std::uint8_t> refresh;       ///< [G] 1: refreshed by the current query
  std::vector<std::int32_t> refreshed;     ///< the segments refreshed by it, ascending
  std::vector<SegmentPair> fresh;          ///< their pairs
  std::vector<SegmentPair> merged;         ///< the next list, before it swaps with Impl::pairs
  std::vector<std::size_t> runs;           ///< bounds of the sorted runs in `fresh`
  bool valid = false;                      ///< the list and references describe the pile
  /// Every segment was refreshed by the current query: the narrow phase drops the listed pairs
  /// that are D + q_a + q_b apart (it computes their distances anyway).
  bool compact = false;
};

/// Pairs per chunk in the chunked phases over candidate pairs (ThreadPool::run_chunks).
constexpr std::int64_t kPairChunk = 2048;

/// Where one chunk of a chunked phase (ThreadPool::run_chunks) left its output: the worker whose
/// lists hold it and its ranges there, merged in chunk order.
struct ChunkOut {
  std::int32_t worker = 0;
  std::int64_t contacts_begin = 0, contacts_end = 0;  ///< in that worker's `contacts`
  std::int64_t pairs_begin = 0, pairs_end = 0;        ///< in that worker's `pairs`
  /// Contacts per solve group and kind (index 3 g + kind: 0 plain, 1 tracked, 2 hot), then
  /// offsets.
  std::array<std::int64_t, 3 * kContactGroups> group_count{};
};

/// Per-worker outputs, merged in worker order.
struct WorkerBuffers {
  std::vector<SegmentPair> pairs;
  std::vector<SegmentPair> pairs_tmp;  ///< scratch of the pair cache's radix sort
  std::vector<std::int32_t> segments;
  std::vector<Contact> contacts;
  std::vector<ToolContact> tool_contacts;
  /// integrate_xpbd: four noodles' masses (x, v, x_prev) and links (stretch and bend
  /// directions and multipliers) as vector lanes, one lane per noodle.
  struct alignas(32) Lanes {
    double v[4];
  };
  std::vector<Lanes> xpbd_lanes;
  std::int64_t count = 0;  ///< integer reductions (order-independent)
  std::int64_t deep = 0;   ///< impulse_positions: contacts still deep in the latest pass
  bool flag = true;        ///< boolean reductions
  double lo = 0.0, hi = 0.0;                        ///< min / max reductions
  std::array<std::int64_t, 256> hist{};             ///< histogram reductions (group_contacts)
};

struct Scratch::Impl {
  Impl(const Model& model, int threads);

  ThreadPool pool;
  Eigen::Matrix3Xd x_prev;   ///< [3 x P] m, positions at the substep's start
  Eigen::Matrix3Xd x_pred;   ///< [3 x P] m, after integration, before contact and pan
  Eigen::Matrix3Xd force;    ///< [3 x P] N, force integrators
  PanPose pan_prev;          ///< the pan's pose at the substep's start
  PanPose pan_now;           ///< the pan's pose at the substep's end
  bool pan_still = true;     ///< the pan rests at the origin over this substep (no motion yet)
  Eigen::Matrix3Xd tool_prev;///< [3 x T] m, world tool feet at the substep's start
  Eigen::Matrix3Xd tool_foot;///< [3 x T] m, world tool feet at the substep's end
  Eigen::Matrix3Xd tool_axis_prev;  ///< [3 x T] unit tool axes (foot to top) at the substep's start
  Eigen::Matrix3Xd tool_axis;       ///< [3 x T] unit tool axes at the substep's end
  std::vector<std::array<double, 6>> tool_sweep;  ///< [T] m, world box (lo xyz, hi xyz) of each
                                                  ///< tool's axis over the coming step
  std::vector<std::int32_t> tool_segments;        ///< segments that can reach a tool this step
  std::vector<std::uint8_t> near_tool;            ///< [G] 1: a tool can shove the segment this step
  bool full_tool_scan = false;                    ///< tests: every segment is a tool candidate
  std::vector<std::uint8_t> touched;   ///< [P] thesis response re-derived this mass
  Eigen::Matrix3Xd held_n;             ///< [3 x P] unit normal of a tool holding the mass this
                                       ///< substep (from the tool towards it), else zero
  std::vector<std::uint8_t> held_flag; ///< [P] 1 where held_n is set (read before held_n)
  std::vector<std::int32_t> held;      ///< masses with a non-zero held_n, to clear them

  std::vector<Aabb> aabb;              ///< [G]
  std::vector<double> grow;            ///< [G] m, how far each box was grown (compute_aabbs)
  std::vector<SegmentSphere> sphere;   ///< [G] segment_spheres
  GridScratch grid;
  std::vector<WorkerBuffers> workers;  ///< [threads]
  std::vector<SegmentPair> pairs;      ///< candidate pairs, sorted
  std::vector<ChunkOut> chunks;        ///< [chunks of pairs] contact_candidates' outputs
  PairCache cache;                     ///< impulse model: the pairs kept between queries
  StepSchedule schedule;               ///< what this step does where (schedule.cpp)
  std::vector<double> reach;           ///< [G] m, contact reach of each segment (impulse model)
  std::vector<Contact> contacts;       ///< the noodle contacts being solved, by group, each
                                       ///< group in pair order
  std::array<std::int64_t, kContactGroups + 1> contact_group{};  ///< first contact of each group
  std::array<std::int64_t, kContactGroups> contact_tracked{};    ///< first tracked contact of each (after its plain ones)
  std::array<std::int64_t, kContactGroups> contact_hot{};        ///< first hot contact of each (they come last)
  std::vector<ActiveContact> active;   ///< per group, from its first contact's index: the
                                       ///< contacts the position passes of this substep acted
                                       ///< on, in the order they became active
  std::vector<std::uint8_t> contact_active;  ///< [contacts] 1: closer than D in this substep
  std::vector<std::uint8_t> mass_bin;  ///< [P] group_contacts: each mass's histogram bin along x
  /// How many, per group; one cache line each: the groups' workers count at the same time.
  struct alignas(64) GroupCount {
    std::int64_t n = 0;
  };
  std::array<GroupCount, kContactGroups> active_count{};
  std::vector<SegmentPair> stat_pairs; ///< the interpenetration statistic's pairs
  std::vector<SegmentPair> oversize_pairs;
  std::int32_t last_contacts = 0;      ///< most contacts resolved in one substep of this step
  bool profiling = false;              ///< set_profiling
  PhaseTimes times;                    ///< accumulated while profiling
};

}  // namespace np::sim
