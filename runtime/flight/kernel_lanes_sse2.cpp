// The lanes of sse2: compiled with its instruction set and -ffp-contract=off (runtime/CMakeLists.txt).
#include "etalon/runtime/flight/kernel_lanes_batch.hpp"

namespace etalon::lanes {
extern const BatchLanes sse2_lanes;
const BatchLanes sse2_lanes = Batch<xsimd::sse2>::lanes;
}  // namespace etalon::lanes
