#include "etalon/runtime/simulation/lockstep.hpp"

#include "etalon/runtime/simulation/lockstep_step.hpp"

#include <vector>

namespace etalon {

bool taken_by_group(const LockstepStep& step) noexcept { return step.taken; }

void take_lockstep_steps(LockstepStep* const* steps, std::size_t n) {
  // A group's runs are of one loop; a mixed group is split by kind, each part taken by its loop.
  std::vector<LockstepStep*> loop, plant;
  for (std::size_t i = 0; i < n; ++i) (steps[i]->kind == LockstepStep::Kind::loop ? loop : plant).push_back(steps[i]);
  if (!loop.empty()) take_loop_steps(loop.data(), loop.size());
  if (!plant.empty()) take_plant_steps(plant.data(), plant.size());
}

}  // namespace etalon
