// The lanes of avx2: compiled with its instruction set and -ffp-contract=off (runtime/CMakeLists.txt).
#include "etalon/runtime/flight/kernel_lanes_batch.hpp"

namespace etalon::lanes {
extern const BatchLanes avx2_lanes;
const BatchLanes avx2_lanes = Batch<xsimd::avx2>::lanes;
}  // namespace etalon::lanes
