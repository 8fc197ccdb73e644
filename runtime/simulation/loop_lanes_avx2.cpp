// The loop lanes of avx2: compiled with its instruction set and -ffp-contract=off (runtime/CMakeLists.txt).
#include "etalon/runtime/simulation/loop_lanes_batch.hpp"

namespace etalon::lanes {
extern const LoopLaneFunctions avx2_loop_lanes;
const LoopLaneFunctions avx2_loop_lanes = LoopLanes<xsimd::batch<double, xsimd::avx2>>::functions;
}  // namespace etalon::lanes
