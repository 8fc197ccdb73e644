// One instruction set's lanes: the generated kernels instantiated for xsimd::batch<double, Arch>.
// Included only by kernel_lanes_<set>.cpp, each compiled for its set without contraction into fused
// multiply–adds (-ffp-contract=off), so a lane's +, -, *, / round as the double kernel's do. It
// names no double instance of a kernel: those are the baseline build's (generated/catalogue.hpp).
#pragma once

#include "etalon/generated/catalogue_kernels.hpp"
#include "etalon/runtime/flight/batch_lanes.hpp"

#include <xsimd/xsimd.hpp>

#include <algorithm>
#include <cstring>
#include <type_traits>

namespace etalon::lanes {

template <class Arch>
struct Batch {
  using B = xsimd::batch<double, Arch>;
  static constexpr std::size_t W = B::size;
  static_assert(std::is_trivially_copyable_v<B>);

  // Fields [0, k) of rows first..first+count (count ≤ W) as k batches; the lanes past count repeat
  // the last row (valid inputs: a padded lane computes what a real one does, and is not stored).
  static void gather(const double* rows, std::size_t stride, std::size_t count, std::size_t k, B* fields) {
    alignas(64) double column[W];
    for (std::size_t f = 0; f < k; ++f) {
      for (std::size_t j = 0; j < W; ++j) column[j] = rows[std::min(j, count - 1) * stride + f];
      fields[f] = B::load_aligned(column);
    }
  }
  static void scatter(const B* fields, std::size_t k, std::size_t count, double* rows, std::size_t stride) {
    alignas(64) double column[W];
    for (std::size_t f = 0; f < k; ++f) {
      fields[f].store_aligned(column);
      for (std::size_t j = 0; j < count; ++j) rows[j * stride + f] = column[j];
    }
  }

  // The batch outputs of a law kernel (LawOutputs) or an error kernel (ErrorOutputs).
  template <class Out>
  using OutputsOf = std::conditional_t<std::is_same_v<Out, generated::LawOutputs>, generated::LawOutputsT<B>,
                                       generated::ErrorOutputsT<B>>;

  // One batch through the kernel, fields in and out. Every output field is written: zero first, so
  // one the kernel leaves (state rates without states, a 3-vector's fourth component) is 0, as the
  // scalar path leaves it.
  template <class Out, class Kernel>
  static void call(Kernel kernel, const B* in_fields, const B* gain_fields, const B* state_fields, B* out_fields) {
    constexpr std::size_t k_in = sizeof(generated::LawInputs) / sizeof(double), k_out = sizeof(Out) / sizeof(double);
    generated::LawInputsT<B> batch_in;
    OutputsOf<Out> batch_out;
    static_assert(sizeof(batch_in) == k_in * sizeof(B) && sizeof(batch_out) == k_out * sizeof(B));
    std::memcpy(static_cast<void*>(&batch_in), in_fields, sizeof batch_in);
    for (std::size_t f = 0; f < k_out; ++f) out_fields[f] = B(0.0);
    std::memcpy(static_cast<void*>(&batch_out), out_fields, sizeof batch_out);
    kernel(batch_in, gain_fields, state_fields, &batch_out);
    std::memcpy(out_fields, static_cast<const void*>(&batch_out), sizeof batch_out);
  }

  template <class Out, class Kernel>
  static void run(Kernel kernel, std::size_t n, const generated::LawInputs* in, const double* gains, int gain_count,
                  const double* states, int state_count, Out* out) {
    constexpr std::size_t k_in = sizeof(generated::LawInputs) / sizeof(double), k_out = sizeof(Out) / sizeof(double);
    B in_fields[k_in], gain_fields[generated::max_gains], state_fields[generated::max_states], out_fields[k_out];
    const auto gc = static_cast<std::size_t>(gain_count), sc = static_cast<std::size_t>(state_count);
    for (std::size_t i = 0; i < n; i += W) {
      const std::size_t count = std::min(W, n - i);
      // LawInputs and Out are their doubles with no padding (static_assert in kernel_lanes.cpp).
      gather(reinterpret_cast<const double*>(in + i), k_in, count, k_in, in_fields);
      gather(gains + i * gc, gc, count, gc, gain_fields);
      if (sc > 0) gather(states + i * sc, sc, count, sc, state_fields);
      call<Out>(kernel, in_fields, gain_fields, state_fields, out_fields);
      scatter(out_fields, k_out, count, reinterpret_cast<double*>(out + i), k_out);
    }
  }

  static void law(std::size_t index, std::size_t n, const generated::LawInputs* in, const double* gains, int gain_count,
                  const double* states, int state_count, generated::LawOutputs* out) {
    run(generated::catalogue_kernels<B>[index].law, n, in, gains, gain_count, states, state_count, out);
  }
  static void error(std::size_t index, std::size_t n, const generated::LawInputs* in, const double* gains,
                    int gain_count, const double* states, int state_count, generated::ErrorOutputs* out) {
    run(generated::catalogue_kernels<B>[index].error, n, in, gains, gain_count, states, state_count, out);
  }
  // Columns: whole batches load and store in place; the tail goes through a padded copy.
  static void load(const double* const* columns, std::size_t k, std::size_t i, std::size_t count, B* fields) {
    alignas(64) double column[W];
    for (std::size_t f = 0; f < k; ++f) {
      if (count == W) {
        fields[f] = B::load_unaligned(columns[f] + i);
        continue;
      }
      for (std::size_t j = 0; j < W; ++j) column[j] = columns[f][i + std::min(j, count - 1)];
      fields[f] = B::load_aligned(column);
    }
  }
  static void store(const B* fields, std::size_t k, std::size_t i, std::size_t count, double* const* columns) {
    alignas(64) double column[W];
    for (std::size_t f = 0; f < k; ++f) {
      if (count == W) {
        fields[f].store_unaligned(columns[f] + i);
        continue;
      }
      fields[f].store_aligned(column);
      for (std::size_t j = 0; j < count; ++j) columns[f][i + j] = column[j];
    }
  }

  template <class Out, class Kernel>
  static void run_columns(Kernel kernel, std::size_t n, const LawColumns& in, int gain_count, int state_count,
                          const OutputColumns& out) {
    constexpr std::size_t k_in = sizeof(generated::LawInputs) / sizeof(double), k_out = sizeof(Out) / sizeof(double);
    static_assert(k_out == sizeof(out.out) / sizeof(out.out[0]));
    B in_fields[k_in], gain_fields[generated::max_gains], state_fields[generated::max_states], out_fields[k_out];
    const auto gc = static_cast<std::size_t>(gain_count), sc = static_cast<std::size_t>(state_count);
    for (std::size_t i = 0; i < n; i += W) {
      const std::size_t count = std::min(W, n - i);
      load(in.in, k_in, i, count, in_fields);
      load(in.gains, gc, i, count, gain_fields);
      load(in.states, sc, i, count, state_fields);
      call<Out>(kernel, in_fields, gain_fields, state_fields, out_fields);
      store(out_fields, k_out, i, count, out.out);
    }
  }
  static void law_columns(std::size_t index, std::size_t n, const LawColumns& in, int gain_count, int state_count,
                          const OutputColumns& out) {
    run_columns<generated::LawOutputs>(generated::catalogue_kernels<B>[index].law, n, in, gain_count, state_count, out);
  }
  static void error_columns(std::size_t index, std::size_t n, const LawColumns& in, int gain_count, int state_count,
                            const OutputColumns& out) {
    run_columns<generated::ErrorOutputs>(generated::catalogue_kernels<B>[index].error, n, in, gain_count, state_count,
                                         out);
  }

  static constexpr BatchLanes lanes{&law, &error, &law_columns, &error_columns};
};

}  // namespace etalon::lanes
