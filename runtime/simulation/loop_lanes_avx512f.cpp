// The loop lanes of avx512f: compiled with its instruction set and -ffp-contract=off (runtime/CMakeLists.txt).
#include "etalon/runtime/simulation/loop_lanes_batch.hpp"

namespace etalon::lanes {
extern const LoopLaneFunctions avx512f_loop_lanes;
const LoopLaneFunctions avx512f_loop_lanes = LoopLanes<xsimd::batch<double, xsimd::avx512f>>::functions;
}  // namespace etalon::lanes
