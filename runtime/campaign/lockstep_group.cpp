#include "etalon/runtime/campaign/lockstep_group.hpp"

#include "etalon/runtime/flight/kernel_lanes.hpp"

#include <boost/context/fiber.hpp>
#include <boost/context/protected_fixedsize_stack.hpp>

#if defined(__SANITIZE_ADDRESS__)
#include <sanitizer/common_interface_defs.h>
#endif

#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

namespace etalon {

namespace {

namespace context = boost::context;

// A fiber's stack: room for a run's deepest frames (the figures' root finding inside a step's
// extension inside the loop), with a guard page below, so an overflow faults instead of writing
// over a neighbour.
constexpr std::size_t stack_size = 512 * 1024;

// Where a stack lies, for AddressSanitizer: a switch between stacks it is not told of makes it
// mistake the fiber's frames for the thread's (its fiber annotations; no-ops in other builds).
struct StackExtent {
  const void* bottom = nullptr;
  std::size_t size = 0;
};

// Before a switch to `to`; `fake` keeps this stack's fake frames (null: this stack ends).
void start_switch(void** fake, const StackExtent& to) {
#if defined(__SANITIZE_ADDRESS__)
  __sanitizer_start_switch_fiber(fake, to.bottom, to.size);
#else
  (void)fake, (void)to;
#endif
}
// On the stack switched to; `from` gets the stack switched from.
void finish_switch(void* fake, StackExtent* from) {
#if defined(__SANITIZE_ADDRESS__)
  __sanitizer_finish_switch_fiber(fake, from ? &from->bottom : nullptr, from ? &from->size : nullptr);
#else
  (void)fake, (void)from;
#endif
}

}  // namespace

// The stacks of a LockstepStacks lent to the fibers of one group, taken back as they end. `extent`
// gets the stack handed out.
class LockstepStackLender {
 public:
  LockstepStackLender(LockstepStacks& stacks, StackExtent& extent) : stacks_(stacks), extent_(extent) {}
  context::stack_context allocate() {
    context::stack_context s;
    if (stacks_.free_.empty()) {
      s = context::protected_fixedsize_stack(stack_size).allocate();
    } else {
      s.sp = stacks_.free_.back().first, s.size = stacks_.free_.back().second;
      stacks_.free_.pop_back();
    }
    extent_ = {static_cast<const char*>(s.sp) - s.size, s.size};  // sp is the stack's top
    return s;
  }
  void deallocate(context::stack_context& s) noexcept { stacks_.free_.emplace_back(s.sp, s.size); }

 private:
  LockstepStacks& stacks_;
  StackExtent& extent_;
};

LockstepStacks::~LockstepStacks() {
  for (const auto& [sp, size] : free_) {
    context::stack_context s;
    s.sp = sp, s.size = size;
    context::protected_fixedsize_stack(stack_size).deallocate(s);
  }
}

namespace {

struct Seat final : StepSeat {
  context::fiber scheduler;  // who resumed this run, while it flies
  context::fiber run;        // the run, while the scheduler works
  StackExtent scheduler_stack, run_stack;
  LockstepStep* pending = nullptr;
  std::size_t index = 0;
  bool flying = false;

  // The scheduler's side: into the run until it awaits a step or ends.
  void resume_run() {
    void* fake = nullptr;
    start_switch(&fake, run_stack);
    run = std::move(run).resume();
    finish_switch(fake, nullptr);
  }
  // The run's side: back to the scheduler until the group has taken the step.
  void await(LockstepStep& step) override {
    pending = &step;
    void* fake = nullptr;
    start_switch(&fake, scheduler_stack);
    scheduler = std::move(scheduler).resume();
    finish_switch(fake, &scheduler_stack);
  }
};

// One lane: each step taken by the group's arithmetic at once, no fiber.
struct AloneSeat final : StepSeat {
  void await(LockstepStep& step) override {
    LockstepStep* const steps[] = {&step};
    take_lockstep_steps(steps, 1);
  }
};

// The runs in fibers, `lanes` of them flying at once; errors[i] what run i let out.
void fly_in_fibers(std::size_t count, std::size_t lanes, const std::function<void(std::size_t, StepSeat&)>& fly,
                   std::vector<std::exception_ptr>& errors, LockstepStacks& stacks) {
  {
    std::vector<Seat> seats(std::min(lanes, count));
    std::size_t next = 0;
    // Starts run `next` in `seat` and flies it to its first step (or its end).
    auto start = [&](Seat& seat) {
      seat.index = next++;
      seat.pending = nullptr;
      seat.flying = true;
      seat.run = context::fiber(std::allocator_arg, LockstepStackLender(stacks, seat.run_stack),
                                [&seat, &fly, &errors](context::fiber&& from) {
                                  finish_switch(nullptr, &seat.scheduler_stack);
                                  seat.scheduler = std::move(from);
                                  try {
                                    fly(seat.index, seat);
                                  } catch (const context::detail::forced_unwind&) {
                                    throw;  // the fiber's own unwinding
                                  } catch (...) {
                                    errors[seat.index] = std::current_exception();
                                  }
                                  seat.flying = false;
                                  start_switch(nullptr, seat.scheduler_stack);  // this stack ends
                                  return std::move(seat.scheduler);
                                });
      seat.resume_run();
    };
    // A seat whose run ended takes the next run, until one is flying or none is left.
    auto refill = [&](Seat& seat) {
      while (!seat.flying && next < count) start(seat);
    };
    for (Seat& seat : seats) refill(seat);
    std::vector<LockstepStep*> steps;
    steps.reserve(seats.size());
    for (;;) {
      steps.clear();
      for (Seat& seat : seats)
        if (seat.flying) steps.push_back(seat.pending);
      if (steps.empty()) break;
      take_lockstep_steps(steps.data(), steps.size());
      for (Seat& seat : seats) {
        if (!seat.flying) continue;
        seat.pending = nullptr;
        seat.resume_run();
        refill(seat);
      }
    }
  }  // every fiber has ended: its stack is back in `stacks`
}

}  // namespace

std::size_t default_lockstep_lanes() noexcept { return 2 * lane_width(widest_instruction_set()); }

void fly_in_lockstep(std::size_t count, std::size_t lanes, const std::function<void(std::size_t, StepSeat&)>& fly,
                     LockstepStacks* stacks) {
  if (lanes < 1 || lanes > max_lockstep_lanes)
    throw std::invalid_argument("lockstep lanes must be in [1, " + std::to_string(max_lockstep_lanes) + "], got " +
                                std::to_string(lanes));
  std::vector<std::exception_ptr> errors(count);
  if (lanes == 1) {
    AloneSeat seat;
    for (std::size_t i = 0; i < count; ++i) try {
        fly(i, seat);
      } catch (...) {
        errors[i] = std::current_exception();
      }
  } else {
    LockstepStacks own;
    fly_in_fibers(count, lanes, fly, errors, stacks ? *stacks : own);
  }
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace etalon
