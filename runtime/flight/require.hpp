#pragma once
// Input checks shared by the runtime: each throws std::invalid_argument whose message names the
// offending quantity and prints its value, so a bad input is never clamped or propagated as NaN.
#include <Eigen/Core>

#include <limits>
#include <string>

namespace etalon {

// Shortest round-trip decimal form of x ("0.1", "-2", "nan", "inf").
std::string format_number(double x);
// "(x, y, z)" / "(a0, a1, a2, a3)" with format_number for each entry.
std::string format_vector(const Eigen::VectorXd& v);

// x must be finite; returns x.
double require_finite(double x, const char* name);
// x must be finite and > 0; returns x.
double require_positive(double x, const char* name);
// Every component of v must be finite; returns v. Inline, with one sum of squares for the usual
// finite v (finite ⇔ the sum is, below ~1e154 per entry); the message is formed out of line.
[[noreturn]] void refuse_non_finite(const Eigen::VectorXd& v, const char* name);
template <int N>
const Eigen::Matrix<double, N, 1>& require_finite(const Eigen::Matrix<double, N, 1>& v, const char* name) {
  static_assert(N == 3 || N == 4, "require_finite takes 3- and 4-vectors");
  if (v.squaredNorm() <= std::numeric_limits<double>::max() || v.allFinite()) return v;
  refuse_non_finite(v, name);
}

}  // namespace etalon
