#pragma once
// What a lockstep group takes (lockstep.hpp): the steps the two loops hand it, each kind taken by
// the loop that defines it. Internal to the simulation library.
#include "etalon/runtime/simulation/lockstep.hpp"
#include "etalon/runtime/simulation/loop_lanes.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstddef>

namespace etalon {

struct LockstepStep {
  enum class Kind { loop, plant };  // the continuous loop's RKF78 try_step; the sampled plant's 5(4) step
  explicit LockstepStep(Kind k) : kind(k) {}
  Kind kind;
  bool taken = false;  // set by the group when it took the step; else the run takes it
};

// The per-run part of a stage at the state columns x: λ normalized over the lanes into `lambda`,
// then, for each live lane l whose state is surely finite, at(l, λ, ω) with its λ and rate (x's
// columns 4..6), which returns false for a value the scalar loop would refuse. A lane failing
// either, or whose at() throws, is no longer live: its run takes the step itself and meets what
// that was.
template <class At>
void for_live_lanes(const LoopLaneFunctions& lanes, std::size_t n, const LaneState& x, double (*lambda)[loop_lanes],
                    bool* live, At&& at) {
  double finite[loop_lanes];
  lanes.normalize(n, x, lambda, finite);
  for (std::size_t l = 0; l < n; ++l) {
    if (!live[l]) continue;
    try {
      live[l] = finite[l] != 0 && at(l, Eigen::Quaterniond(lambda[0][l], lambda[1][l], lambda[2][l], lambda[3][l]),
                                     Eigen::Vector3d(x[4][l], x[5][l], x[6][l]));
    } catch (...) {
      live[l] = false;
    }
  }
}

// The n ≤ loop_lanes steps of one kind, taken together (closed_loop.cpp: loop; plant_step.cpp:
// plant).
void take_loop_steps(LockstepStep* const* steps, std::size_t n);
void take_plant_steps(LockstepStep* const* steps, std::size_t n);

}  // namespace etalon
