#pragma once
/// \file schedule.hpp
/// The step's schedule: what work a step does and where, decided once at its start
/// (plan_step, schedule.cpp) and only read by the phases. For the impulse model it holds the
/// contact pass policy (a falling pile, a few fast noodles, or neither) and, with solver.rest,
/// which noodles rest. Internal to bake/sim and its tests.

#include <cstdint>
#include <vector>

namespace np::sim {

struct Model;

/// Which noodle contacts the later position passes visit, and how many passes a substep makes.
enum class ContactPasses {
  kActive,  ///< nothing moves more than D a step: two passes, the second over the contacts
            ///< the first acted on
  kHot,     ///< a few noodles do (StepSchedule::hot_mass): four passes, the later ones over the
            ///< active contacts and every hot contact
  kEvery,   ///< the pile falls: four passes, the later ones over every contact
};

struct StepSchedule {
  explicit StepSchedule(const Model& model);

  /// The pile falls: contacts (or the thesis model's candidate pairs) are found every substep.
  bool every_substep = false;
  ContactPasses passes = ContactPasses::kActive;
  /// [P] 1: the mass's noodle has a mass moving more than D a step while the pile is not
  /// falling; contacts touching such a noodle are "hot" (impulse_positions).
  std::vector<std::uint8_t> hot_mass;
  std::vector<std::int32_t> hot_strands;  ///< noodles with a mass faster than D a step; hot_mass
                                          ///< marks theirs, or none
  /// [P] 1: the mass's noodle rests this step (rest.cpp): held still, no contact with another
  /// resting noodle, the fixed side of its contacts with moving ones.
  std::vector<std::uint8_t> asleep;
  std::int64_t resting_masses = 0;          ///< masses asleep marks
  std::vector<std::uint8_t> wake;           ///< [S] 1: a resting noodle a fast one touches
  std::vector<std::int32_t> awake_strands;  ///< the noodles not at rest, ascending (XPBD integrates these)
};

}  // namespace np::sim
