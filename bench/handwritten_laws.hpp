#pragma once
// Straightforward hand-written Eigen implementations of the printed laws, written from the paper's
// formulas for the benchmarks' "hand-written" column, independently of symbolic/ and the generator:
// Eigen quaternions and vectors, no common-subexpression work beyond what reads naturally. Same
// uniform signature as the generated catalogue, so a benchmark calls both the same way; their
// agreement with the generated kernels is tested (tests/test_bench_twins.cpp).
//
// Laws with a twin: (5.1)-(5.6), (5.7)-(5.12), (2.22)+(2.23), and the scalar singular laws by their
// onboard prints (2.11) = (5.13), (2.12) = (5.14), (2.13) = (5.15), (2.14) = (5.16). No twin: the
// matrix-gain laws (2.1)-(2.4) with (2.5)/(2.6) (their printed forms use C(v), S(Θ) of Part 1, not
// printed in Part 2) and (2.17) (printed only as a 4-D quaternion relation).
#include "generated/law_interface.hpp"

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
