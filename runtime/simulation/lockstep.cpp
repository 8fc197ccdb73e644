#include "etalon/runtime/simulation/lockstep.hpp"

#include "etalon/runtime/simulation/lockstep_step.hpp"
#include "etalon/runtime/simulation/loop_lanes.hpp"

#include <algorithm>

namespace etalon {

bool taken_by_group(const LockstepStep& step) noexcept { return step.taken; }

void take_lockstep_steps(LockstepStep* const* steps, std::size_t n) {
  // A group's runs are of one loop; a mixed group is split by kind, each part taken by its loop.
  for (std::size_t first = 0; first < n; first += loop_lanes) {
    LockstepStep* loop[loop_lanes];
    LockstepStep* plant[loop_lanes];
    std::size_t loops = 0, plants = 0;
    for (std::size_t i = first; i < std::min(n, first + loop_lanes); ++i)
      (steps[i]->kind == LockstepStep::Kind::loop ? loop[loops++] : plant[plants++]) = steps[i];
    if (loops > 0) take_loop_steps(loop, loops);
    if (plants > 0) take_plant_steps(plant, plants);
  }
}

}  // namespace etalon
