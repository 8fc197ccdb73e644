// What one instruction set's translation unit (kernel_lanes_<set>.cpp) gives kernel_lanes.cpp: the
// catalogue's kernels over lanes, by catalogue index. Standard and generated headers only, so that
// a unit compiled for one set shares no inline code with the others.
#pragma once

#include "etalon/generated/law_interface.hpp"

#include <cstddef>

namespace etalon {

// Instants as columns (structure of arrays): field f of instant i is column[f][i]. The fields are
// the structs' doubles in their order: LawInputs' 26 (λ, ω_X, λ°, ω_Z°, ε_Z°, J, M_X), the law's
// packed gains and states, and LawOutputs' 8 (ε_X, U_X, state rates) or ErrorOutputs' 8 (x, ẋ).
struct LawColumns {
  const double* in[26];
  const double* gains[generated::max_gains];
  const double* states[generated::max_states];
};
struct OutputColumns {
  double* out[8];
};

struct BatchLanes {
  void (*law)(std::size_t index, std::size_t n, const generated::LawInputs* in, const double* gains, int gain_count,
              const double* states, int state_count, generated::LawOutputs* out);
  void (*error)(std::size_t index, std::size_t n, const generated::LawInputs* in, const double* gains, int gain_count,
                const double* states, int state_count, generated::ErrorOutputs* out);
  void (*law_columns)(std::size_t index, std::size_t n, const LawColumns& in, int gain_count, int state_count,
                      const OutputColumns& out);
  void (*error_columns)(std::size_t index, std::size_t n, const LawColumns& in, int gain_count, int state_count,
                        const OutputColumns& out);
};

}  // namespace etalon
