// The lanes of avx512f: compiled with its instruction set and -ffp-contract=off (runtime/CMakeLists.txt).
#include "etalon/runtime/flight/kernel_lanes_batch.hpp"

namespace etalon::lanes {
extern const BatchLanes avx512f_lanes;
const BatchLanes avx512f_lanes = Batch<xsimd::avx512f>::lanes;
}  // namespace etalon::lanes
