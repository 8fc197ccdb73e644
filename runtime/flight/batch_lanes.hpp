// What one instruction set's translation unit (kernel_lanes_<set>.cpp) gives kernel_lanes.cpp: the
// catalogue's kernels over lanes, by catalogue index. Standard and generated headers only, so that
// a unit compiled for one set shares no inline code with the others.
#pragma once

#include "etalon/generated/law_interface.hpp"

#include <cstddef>

namespace etalon {

struct BatchLanes {
  void (*law)(std::size_t index, std::size_t n, const generated::LawInputs* in, const double* gains, int gain_count,
              const double* states, int state_count, generated::LawOutputs* out);
  void (*error)(std::size_t index, std::size_t n, const generated::LawInputs* in, const double* gains, int gain_count,
                const double* states, int state_count, generated::ErrorOutputs* out);
};

}  // namespace etalon
