#include "etalon/runtime/flight/kernel_lanes.hpp"

#include "etalon/generated/catalogue.hpp"

#include <cstring>
#include <iterator>
#include <stdexcept>
#include <string>

#if ETALON_X86_LANES
#include <xsimd/config/xsimd_cpuid.hpp>
#endif

namespace etalon {

#if ETALON_X86_LANES
namespace lanes {
extern const BatchLanes sse2_lanes;
extern const BatchLanes avx2_lanes;
extern const BatchLanes avx512f_lanes;
}  // namespace lanes
#endif

namespace {

static_assert(sizeof(generated::LawInputs) == 26 * sizeof(double), "LawInputs is its doubles, unpadded");
static_assert(sizeof(generated::LawOutputs) == 8 * sizeof(double), "LawOutputs is its doubles, unpadded");
static_assert(sizeof(generated::ErrorOutputs) == 8 * sizeof(double), "ErrorOutputs is its doubles, unpadded");

const BatchLanes* batch_lanes(InstructionSet set) noexcept {
#if ETALON_X86_LANES
  switch (set) {
    case InstructionSet::sse2: return &lanes::sse2_lanes;
    case InstructionSet::avx2: return &lanes::avx2_lanes;
    case InstructionSet::avx512f: return &lanes::avx512f_lanes;
    case InstructionSet::scalar: break;
  }
#else
  (void)set;
#endif
  return nullptr;
}

std::size_t catalogue_index(const Law& law) {
  const generated::LawEntry* e = &law.entry();
  for (std::size_t i = 0; i < std::size(generated::catalogue); ++i)
    if (e == &generated::catalogue[i]) return i;
  throw std::invalid_argument(std::string("law ") + law.id() + " is not of the generated catalogue: no lanes for it");
}

void require_runs_here(InstructionSet set) {
  if (!runs_here(set))
    throw std::invalid_argument(std::string("instruction set ") + to_string(set) + " does not run here (widest: " +
                                to_string(widest_instruction_set()) + ")");
}

template <class Out>
void check(const Law& law, std::size_t n, const generated::LawInputs* in, const double* gains, const double* states,
           const Out* out, InstructionSet set) {
  require_runs_here(set);
  if (n == 0) return;
  if (!in || !out || (!gains && law.entry().gain_count > 0) || (!states && law.state_count() > 0))
    throw std::invalid_argument("kernel lanes over n = " + std::to_string(n) + " instants need every array, got a null " +
                                (!in ? "in" : !out ? "out" : !gains ? "gains" : "states"));
}

void check_columns(const Law& law, std::size_t n, const LawColumns& in, const OutputColumns& out, InstructionSet set) {
  require_runs_here(set);
  if (n == 0) return;
  auto refuse = [n](const std::string& what) {
    throw std::invalid_argument("kernel columns over n = " + std::to_string(n) + " instants need every column, got a null " + what);
  };
  for (std::size_t f = 0; f < std::size(in.in); ++f)
    if (!in.in[f]) refuse("input column " + std::to_string(f));
  for (int f = 0; f < law.entry().gain_count; ++f)
    if (!in.gains[f]) refuse("gain column " + std::to_string(f));
  for (int f = 0; f < law.state_count(); ++f)
    if (!in.states[f]) refuse("state column " + std::to_string(f));
  for (std::size_t f = 0; f < std::size(out.out); ++f)
    if (!out.out[f]) refuse("output column " + std::to_string(f));
}

// The scalar path over rows: the double kernel instant by instant, each output zeroed first (as the
// batches leave the fields a kernel does not write).
template <class Out, class Kernel>
void scalar_rows(const Law& law, Kernel kernel, std::size_t n, const generated::LawInputs* in, const double* gains,
                 const double* states, Out* out) {
  const auto gc = static_cast<std::size_t>(law.entry().gain_count), sc = static_cast<std::size_t>(law.state_count());
  for (std::size_t i = 0; i < n; ++i) {
    out[i] = Out{};
    kernel(in[i], gains + i * gc, sc ? states + i * sc : nullptr, out + i);
  }
}

// The scalar path over columns: each instant gathered into the double kernel's structs.
template <class Out, class Kernel>
void scalar_columns(const Law& law, Kernel kernel, std::size_t n, const LawColumns& in, const OutputColumns& out) {
  const int gc = law.entry().gain_count, sc = law.state_count();
  for (std::size_t i = 0; i < n; ++i) {
    double x[26], g[generated::max_gains], s[generated::max_states], y[8];
    for (std::size_t f = 0; f < 26; ++f) x[f] = in.in[f][i];
    for (int f = 0; f < gc; ++f) g[f] = in.gains[f][i];
    for (int f = 0; f < sc; ++f) s[f] = in.states[f][i];
    generated::LawInputs instant;
    std::memcpy(static_cast<void*>(&instant), x, sizeof instant);
    Out result{};
    kernel(instant, g, sc ? s : nullptr, &result);
    std::memcpy(y, static_cast<const void*>(&result), sizeof y);
    for (std::size_t f = 0; f < 8; ++f) out.out[f][i] = y[f];
  }
}

}  // namespace

void law_kernel_columns(const Law& law, std::size_t n, const LawColumns& in, const OutputColumns& out, InstructionSet set) {
  const std::size_t index = catalogue_index(law);
  check_columns(law, n, in, out, set);
  if (const BatchLanes* b = batch_lanes(set)) return b->law_columns(index, n, in, law.entry().gain_count, law.state_count(), out);
  scalar_columns<generated::LawOutputs>(law, law.entry().kernel, n, in, out);
}

void error_kernel_columns(const Law& law, std::size_t n, const LawColumns& in, const OutputColumns& out,
                          InstructionSet set) {
  const std::size_t index = catalogue_index(law);
  check_columns(law, n, in, out, set);
  if (const BatchLanes* b = batch_lanes(set))
    return b->error_columns(index, n, in, law.entry().gain_count, law.state_count(), out);
  scalar_columns<generated::ErrorOutputs>(law, law.entry().error_kernel, n, in, out);
}

const char* to_string(InstructionSet set) noexcept {
  switch (set) {
    case InstructionSet::scalar: return "scalar";
    case InstructionSet::sse2: return "sse2";
    case InstructionSet::avx2: return "avx2";
    case InstructionSet::avx512f: return "avx512f";
  }
  return "?";
}

std::size_t lane_width(InstructionSet set) noexcept {
  switch (set) {
    case InstructionSet::scalar: return 1;
    case InstructionSet::sse2: return 2;
    case InstructionSet::avx2: return 4;
    case InstructionSet::avx512f: return 8;
  }
  return 1;
}

bool runs_here(InstructionSet set) noexcept {
  if (set == InstructionSet::scalar) return true;
#if ETALON_X86_LANES
  const auto cpu = xsimd::available_architectures();
  switch (set) {
    case InstructionSet::sse2: return cpu.sse2 != 0;
    case InstructionSet::avx2: return cpu.avx2 != 0;
    case InstructionSet::avx512f: return cpu.avx512f != 0;
    case InstructionSet::scalar: break;
  }
#endif
  return false;
}

InstructionSet widest_instruction_set() noexcept {
  for (InstructionSet s : {InstructionSet::avx512f, InstructionSet::avx2, InstructionSet::sse2})
    if (runs_here(s)) return s;
  return InstructionSet::scalar;
}

void law_kernel_lanes(const Law& law, std::size_t n, const generated::LawInputs* in, const double* gains,
                      const double* states, generated::LawOutputs* out, InstructionSet set) {
  const std::size_t index = catalogue_index(law);
  check(law, n, in, gains, states, out, set);
  if (const BatchLanes* b = batch_lanes(set))
    return b->law(index, n, in, gains, law.entry().gain_count, states, law.state_count(), out);
  scalar_rows(law, law.entry().kernel, n, in, gains, states, out);
}

void error_kernel_lanes(const Law& law, std::size_t n, const generated::LawInputs* in, const double* gains,
                        const double* states, generated::ErrorOutputs* out, InstructionSet set) {
  const std::size_t index = catalogue_index(law);
  check(law, n, in, gains, states, out, set);
  if (const BatchLanes* b = batch_lanes(set))
    return b->error(index, n, in, gains, law.entry().gain_count, states, law.state_count(), out);
  scalar_rows(law, law.entry().error_kernel, n, in, gains, states, out);
}

}  // namespace etalon
