#pragma once
// Straightforward hand-written Eigen implementations of the printed laws, written from the paper's
// formulas for the benchmarks' "hand-written" column, independently of symbolic/ and the generator:
// Eigen quaternions and vectors, no common-subexpression work beyond what reads naturally. Same
// uniform signature as the generated catalogue, so a benchmark calls both the same way; their
// agreement with the generated kernels is tested (tests/test_bench_twins.cpp).
//
// Every law of the catalogue has a twin: (5.1)-(5.6), (5.7)-(5.12), (2.22)+(2.23); the scalar
// singular laws by their onboard prints (2.11) = (5.13), (2.12) = (5.14), (2.13) = (5.15),
// (2.14) = (5.16); (2.17) as the printed 4-D quaternion relation, split into ω̇0 (scalar part) and
// δε_X (vector part), with ṡ from (2.21). The matrix-gain laws (2.1)-(2.4) with (2.5)/(2.6) print
// their controls through C(v), S(Θ) of Part 1, not printed in Part 2: their twins solve the
// reference form (1.1)/(1.2) for δu_ξ or Δu_X instead (ÿ = A u + b from the error kinematics
// 2ν̇ = δω_ξ∘ν, 2ν̇* = ν*∘Δω_X, u = A⁻¹(…) with a 3×3 Eigen inverse), then apply (2.5)/(2.6).
#include "etalon/generated/law_interface.hpp"

#include <vector>

namespace etalon::bench {

struct HandwrittenLaw {
  const char* id;   // the generated catalogue's id of the same law
  const char* printed;   // the formulas it implements
  generated::LawKernel kernel;
};

// Every twin, ordered by id.
const std::vector<HandwrittenLaw>& handwritten_laws();
// The twin of a law id, or nullptr.
const HandwrittenLaw* find_handwritten(const char* id);

}  // namespace etalon::bench
