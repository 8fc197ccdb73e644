#pragma once
// Runs flown in lockstep on one thread, the campaign engine's batch lanes: each run in its own
// fiber (Boost.Context), each continuous loop's error-controlled steps taken together with those of
// the runs beside it (take_lockstep_steps, lockstep.hpp), so that the law's kernel runs over SIMD
// lanes. A run's steps are the bits its own stepper gives: its figures do not depend on the lanes,
// on which runs share them, or on the order runs finish in. A run that finishes frees its lane for
// the next; a lane whose step the group cannot take to the bit takes it alone (masked, not waited
// for).
#include "etalon/runtime/simulation/lockstep.hpp"

#include <cstddef>
#include <functional>
#include <utility>
#include <vector>

namespace etalon {

// The most lanes a group flies at once (lanes beyond one kernel call's width buy nothing more).
inline constexpr std::size_t max_lockstep_lanes = 64;

// The fibers' stacks a thread's successive groups reuse: mapping stacks for each group would cost
// system calls that the threads of a process take in turn. Not shared between threads.
class LockstepStacks {
 public:
  LockstepStacks() = default;
  LockstepStacks(const LockstepStacks&) = delete;
  LockstepStacks& operator=(const LockstepStacks&) = delete;
  ~LockstepStacks();

 private:
  friend class LockstepStackLender;
  std::vector<std::pair<void*, std::size_t>> free_;  // (top, size) of each stack not in use
};

// fly(i, seat) for i = 0 … count − 1, up to `lanes` of them at a time, every one to its end; `fly`
// hands `seat` to the run (FlyOptions::seat). lanes in [1, max_lockstep_lanes], else
// std::invalid_argument naming it; with 1 each run flies alone, one after the other. An exception
// `fly` lets out is rethrown once every run has ended (the first, by index). `stacks`: the
// calling thread's, reused (null: the group's own).
void fly_in_lockstep(std::size_t count, std::size_t lanes, const std::function<void(std::size_t, StepSeat&)>& fly,
                     LockstepStacks* stacks = nullptr);

// The lanes a campaign's group flies by default: the widest instruction set's doubles per register
// (kernel_lanes.hpp), twice, so that a run taking a step alone leaves the others a full register.
std::size_t default_lockstep_lanes() noexcept;

}  // namespace etalon
