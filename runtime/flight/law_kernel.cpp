#include "runtime/flight/law_kernel.hpp"

#include "generated/catalogue.hpp"
#include "runtime/flight/quaternion.hpp"
#include "runtime/flight/require.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

namespace etalon {

namespace {

void require_finite_output(const Eigen::Vector3d& v, const char* name, Algorithm algorithm) {
  if (!v.allFinite())
    throw std::runtime_error(std::string("law ") + equations(algorithm) + " returned non-finite " +
                             name + " " + format_vector(v));
}

void require_finite_output(double x, const char* name, Algorithm algorithm) {
  if (!std::isfinite(x))
    throw std::runtime_error(std::string("law ") + equations(algorithm) + " returned non-finite " +
                             name + " " + format_number(x));
}

// The generated kernel of the algorithm, found in the generated catalogue by its equations.
generated::LawKernel kernel_of(Algorithm algorithm) {
  for (const auto& entry : generated::catalogue)
    if (std::string(entry.equations) == equations(algorithm)) return entry.kernel;
  throw std::invalid_argument(std::string("no generated kernel for ") + equations(algorithm));
}

}  // namespace

LawOutput evaluate_law(Algorithm algorithm, const Eigen::Quaterniond& lambda,
                       const Eigen::Vector3d& omega_x, const ProgramSample& program, double s,
                       double omega0, const ScalarGains& gains, const InertiaTensor& inertia,
                       const Eigen::Vector3d& M) {
  require_unit(lambda, "lambda");
  require_finite(omega_x, "omega_x");
  require_unit(program.lambda, "program lambda");
  require_finite(program.omega_z, "program omega_z");
  require_finite(program.eps_z, "program eps_z");
  require_positive(s, "s");
  require_finite(omega0, "omega0");
  require_finite(M, "M");

  double l[4], lp[4];
  to_array(lambda, l);
  to_array(program.lambda, lp);
  const std::array<double, 6> J = inertia.packed();
  double eps_x[3], torque[3], aux_rate[2];
  kernel_of(algorithm)(l, omega_x.data(), lp, program.omega_z.data(), program.eps_z.data(), s,
                      omega0, gains.p0(), gains.q0(), J.data(), M.data(), eps_x, torque, aux_rate);
  const LawOutput out{Eigen::Vector3d(eps_x[0], eps_x[1], eps_x[2]),
                      Eigen::Vector3d(torque[0], torque[1], torque[2]), aux_rate[0], aux_rate[1]};
  require_finite_output(out.eps_x, "eps_x", algorithm);
  require_finite_output(out.torque, "torque", algorithm);
  require_finite_output(out.s_dot, "s_dot", algorithm);
  require_finite_output(out.omega0_dot, "omega0_dot", algorithm);
  return out;
}

}  // namespace etalon
