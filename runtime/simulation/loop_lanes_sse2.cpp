// The loop lanes of sse2: compiled with its instruction set and -ffp-contract=off (runtime/CMakeLists.txt).
#include "etalon/runtime/simulation/loop_lanes_batch.hpp"

namespace etalon::lanes {
extern const LoopLaneFunctions sse2_loop_lanes;
const LoopLaneFunctions sse2_loop_lanes = LoopLanes<xsimd::batch<double, xsimd::sse2>>::functions;
}  // namespace etalon::lanes
