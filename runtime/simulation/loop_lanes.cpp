#include "etalon/runtime/simulation/loop_lanes.hpp"

#include "etalon/runtime/flight/kernel_lanes.hpp"

#include "etalon/runtime/simulation/loop_lanes_batch.hpp"

namespace etalon {

namespace lanes {
#if ETALON_X86_LANES
extern const LoopLaneFunctions sse2_loop_lanes, avx2_loop_lanes, avx512f_loop_lanes;
#endif
}  // namespace lanes

const LoopLaneFunctions& loop_lane_functions(InstructionSet set) {
  static constexpr LoopLaneFunctions one_lane = lanes::LoopLanes<double>::functions;
  switch (set) {
#if ETALON_X86_LANES
    case InstructionSet::sse2:
      return lanes::sse2_loop_lanes;
    case InstructionSet::avx2:
      return lanes::avx2_loop_lanes;
    case InstructionSet::avx512f:
      return lanes::avx512f_loop_lanes;
#endif
    default:
      return one_lane;
  }
}

}  // namespace etalon
