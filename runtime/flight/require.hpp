#pragma once
// Input checks shared by the runtime: each throws std::invalid_argument whose message names the
// offending quantity and prints its value, so a bad input is never clamped or propagated as NaN.
#include <Eigen/Core>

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
// Every component of v must be finite; returns v.
const Eigen::Vector3d& require_finite(const Eigen::Vector3d& v, const char* name);
const Eigen::Vector4d& require_finite(const Eigen::Vector4d& v, const char* name);

}  // namespace etalon
