#pragma once
// The error quaternion the scalar-gain algorithms drive to 1 (N for δ, N* for Δ): what the
// simulators report as μ = N − 1 and what the exact transient of sec. 3.1 starts from.
#include "runtime/flight/algorithm.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace etalon {

// The error quaternion the algorithm drives to 1, from the unit λ, λ° and the controller state s:
// δ: N = Λ∘λ̄° = λ∘λ̄°/s;  Δ: N* = λ̄°∘Λ = λ̄°∘λ/s  (Λ = λ/s, s = |N| = |N*|⁻¹ by (2.28)).
// Throws std::invalid_argument unless λ, λ° are unit and s > 0.
Eigen::Vector4d error_quaternion(Algorithm algorithm, const Eigen::Quaterniond& lambda,
                                 const Eigen::Quaterniond& lambda_p, double s);

}  // namespace etalon
