// The step's schedule (schedule.hpp): the impulse model's contact pass policy and the hot
// noodles, decided from the speeds at the step's start; rest.cpp adds which noodles rest.
#include "bake/sim/schedule.hpp"

#include "atlas/np_assert.hpp"
#include "bake/sim/step_phases.hpp"

namespace np::sim {
namespace {

// The impulse model treats the pile as falling when more than one mass in this many moves more
// than D in a step; a few fast masses (a noodle flicked by a chopstick) only make their own
// noodles' contacts "hot" (four position passes), which interpenetrates less and costs less than
// treating the whole pile as falling.
constexpr std::int64_t kFallingShare = 32;

// Clears the last step's hot marks, lists in hot_strands every noodle with a mass faster than
// `speed`, and returns how many masses are.
std::int64_t find_fast(const Model& m, const State& st, StepSchedule& plan, double speed) {
  for (const std::int32_t s : plan.hot_strands)
    std::fill(plan.hot_mass.begin() + m.strand_offsets[uz(s)], plan.hot_mass.begin() + m.strand_offsets[uz(s) + 1], 0);
  plan.hot_strands.clear();
  std::int64_t n = 0;
  for (std::int32_t s = 0; s < m.strands; ++s) {
    std::int64_t in_strand = 0;
    for (auto i = m.strand_offsets[uz(s)]; i < m.strand_offsets[uz(s) + 1]; ++i)
      in_strand += st.v.col(i).squaredNorm() > speed * speed ? 1 : 0;
    if (in_strand > 0) plan.hot_strands.push_back(s);
    n += in_strand;
  }
  return n;
}

// Marks in hot_mass the masses of the noodles hot_strands lists.
void mark_hot(const Model& m, StepSchedule& plan) {
  for (const std::int32_t s : plan.hot_strands)
    std::fill(plan.hot_mass.begin() + m.strand_offsets[uz(s)], plan.hot_mass.begin() + m.strand_offsets[uz(s) + 1], 1);
}

}  // namespace

StepSchedule::StepSchedule(const Model& m)
    : hot_mass(uz(m.masses), 0), asleep(uz(m.masses), 0), wake(uz(m.strands), 0) {
  hot_strands.reserve(uz(m.strands));
  awake_strands.reserve(uz(m.strands));
  for (std::int32_t s = 0; s < m.strands; ++s) awake_strands.push_back(s);
}

void plan_step(const Model& m, State& st, Scratch::Impl& w) {
  StepSchedule& plan = w.schedule;
  NP_ASSERT(plan.hot_mass.size() == uz(m.masses) && plan.wake.size() == uz(m.strands));
  const bool thesis = m.spec.contact.model == ContactModel::kThesis;
  // While the pile falls (for the thesis model: while anything moves more than D in a step),
  // contacts or candidate pairs are found every substep.
  const double fast = m.contact_distance_m / m.dt_s;
  const std::int64_t fast_masses = find_fast(m, st, plan, fast);
  plan.every_substep = m.substeps > 1 && (thesis ? fast_masses > 0 : fast_masses * kFallingShare > m.masses);
  // The impulse model's position passes: while the pile falls, over every contact; with a few
  // fast noodles, over their contacts ("hot") and the active ones.
  plan.passes = fast_masses == 0     ? ContactPasses::kActive
                : plan.every_substep ? ContactPasses::kEvery
                                     : ContactPasses::kHot;
  if (!thesis && plan.passes == ContactPasses::kHot) mark_hot(m, plan);
  update_rest(m, st, w);
}

}  // namespace np::sim
