// The generated kernels over lanes of instants: one call evaluates a law (or its error variable) at
// n instants, a SIMD batch of them at a time. The batch kernels are the same generated templates as
// the double ones (generated/catalogue_kernels.hpp) instantiated for xsimd batches, so every instant
// gets the double kernel's result to the bit, on every instruction set.
//
// These are the raw kernels: no checks of the inputs (Law::evaluate's front end is per instant).
#pragma once

#include "etalon/generated/law_interface.hpp"
#include "etalon/runtime/flight/batch_lanes.hpp"
#include "etalon/runtime/flight/law.hpp"

#include <cstddef>

namespace etalon {

// The instruction sets lanes run on, narrowest first; scalar is the double kernel, one instant at
// a time (the fallback on any processor).
enum class InstructionSet { scalar, sse2, avx2, avx512f };

const char* to_string(InstructionSet set) noexcept;
// Doubles per batch: 1, 2, 4, 8.
std::size_t lane_width(InstructionSet set) noexcept;
// Whether this build has the set's batch kernels and this processor executes them.
bool runs_here(InstructionSet set) noexcept;
// The widest set that runs here: what the lanes use unless told otherwise.
InstructionSet widest_instruction_set() noexcept;

// Instant i reads in[i], gains + i·law.entry().gain_count and states + i·law.entry().state_count
// (states may be null for a law without states) and writes every field of out[i] (those the law
// has no value for, 0). std::invalid_argument for a set that does not run here, a law not of the
// generated catalogue, or a null array with n > 0.
void law_kernel_lanes(const Law& law, std::size_t n, const generated::LawInputs* in, const double* gains,
                      const double* states, generated::LawOutputs* out,
                      InstructionSet set = widest_instruction_set());
void error_kernel_lanes(const Law& law, std::size_t n, const generated::LawInputs* in, const double* gains,
                        const double* states, generated::ErrorOutputs* out,
                        InstructionSet set = widest_instruction_set());

// The same over columns (LawColumns, OutputColumns in batch_lanes.hpp): the layout a campaign's
// lanes keep their runs in, where a batch loads and stores without transposing. The law's
// gain_count and state_count columns are read; all 8 output columns are written (0 where the law
// has no value). std::invalid_argument as above, naming a null column.
void law_kernel_columns(const Law& law, std::size_t n, const LawColumns& in, const OutputColumns& out,
                        InstructionSet set = widest_instruction_set());
void error_kernel_columns(const Law& law, std::size_t n, const LawColumns& in, const OutputColumns& out,
                          InstructionSet set = widest_instruction_set());

}  // namespace etalon
