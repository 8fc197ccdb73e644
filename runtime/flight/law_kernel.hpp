#pragma once
// Checked Eigen front end of the generated law kernels (generated/README.md). The law's formulas
// (5.2)-(5.6) and (5.8)-(5.12) live only in generated/; this file converts, validates and checks.
#include "runtime/flight/algorithm.hpp"
#include "runtime/flight/inertia_tensor.hpp"
#include "runtime/flight/program_motion.hpp"
#include "runtime/flight/scalar_gains.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace etalon {

struct LawOutput {
  Eigen::Vector3d eps_x;   // ε_X, required absolute angular acceleration (5.5)/(5.11), body axes
  Eigen::Vector3d torque;  // U_X (5.6)/(5.12), body axes
  double s_dot;            // ṡ of (5.3)/(5.9)
  double omega0_dot;       // ω̇0 of (5.3)/(5.9)
};

// One evaluation of the algorithm's law at the body state (λ, ω_X), the program sample, the
// controller states s, ω0 and the external torque M_X the law compensates.
// Throws std::invalid_argument naming the input unless λ and λ° are unit, ω_X, ω_Z°, ε_Z°, ω0 and M
// finite, s finite and > 0; throws std::runtime_error if the kernel returns a non-finite value.
LawOutput evaluate_law(Algorithm algorithm, const Eigen::Quaterniond& lambda,
                       const Eigen::Vector3d& omega_x, const ProgramSample& program, double s,
                       double omega0, const ScalarGains& gains, const InertiaTensor& inertia,
                       const Eigen::Vector3d& M);

}  // namespace etalon
