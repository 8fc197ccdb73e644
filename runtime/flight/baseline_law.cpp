#include "etalon/runtime/flight/baseline_law.hpp"

#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/flight/require.hpp"

#include <cmath>
#include <stdexcept>

namespace etalon {

const char* to_string(BaselineKind kind) {
  switch (kind) {
    case BaselineKind::quaternion_pd: return "quaternion_pd";
    case BaselineKind::hysteretic_quaternion_pd: return "hysteretic_quaternion_pd";
    case BaselineKind::mrp_pd: return "mrp_pd";
  }
  return "unknown";
}

std::optional<BaselineKind> baseline_kind(const std::string& name) {
  for (BaselineKind k : {BaselineKind::quaternion_pd, BaselineKind::hysteretic_quaternion_pd, BaselineKind::mrp_pd})
    if (name == to_string(k)) return k;
  return std::nullopt;
}

BaselineLaw::BaselineLaw(BaselineKind kind, double zeta, double omega_n, const InertiaTensor& inertia,
                         double hysteresis)
    : kind_(kind), inertia_(inertia), position_gain_(0), rate_gain_(0), hysteresis_(hysteresis) {
  require_positive(zeta, "zeta");
  require_positive(omega_n, "omega_n");
  if (!(hysteresis >= 0 && hysteresis < 1))
    throw std::invalid_argument("hysteresis width must be in [0, 1), got " + format_number(hysteresis));
  // The small-angle linearization: q_v ≈ θ/2 (quaternion), σ ≈ θ/4 (MRP).
  position_gain_ = (kind == BaselineKind::mrp_pd ? 4.0 : 2.0) * omega_n * omega_n;
  rate_gain_ = 2 * zeta * omega_n;
}

Eigen::Vector3d BaselineLaw::torque(const Eigen::Quaterniond& lambda, const Eigen::Vector3d& omega_x,
                                    const ProgramSample& program, const Eigen::Vector3d& M) {
  int h = h_, sign = 1;
  const Eigen::Vector3d U = evaluate(lambda, omega_x, program, M, true, h, sign);
  h_ = h;
  last_sign_ = sign;
  return U;
}

Eigen::Vector3d BaselineLaw::torque_held(const Eigen::Quaterniond& lambda, const Eigen::Vector3d& omega_x,
                                         const ProgramSample& program, const Eigen::Vector3d& M) const {
  int h = h_, sign = 1;
  return evaluate(lambda, omega_x, program, M, false, h, sign);
}

void BaselineLaw::commit(const Eigen::Quaterniond& lambda, const ProgramSample& program) {
  int h = h_, sign = 1;
  evaluate(lambda, Eigen::Vector3d::Zero(), program, Eigen::Vector3d::Zero(), true, h, sign);
  h_ = h;
  last_sign_ = sign;
}

Eigen::Vector3d BaselineLaw::evaluate(const Eigen::Quaterniond& lambda_in, const Eigen::Vector3d& omega_x,
                                      const ProgramSample& program, const Eigen::Vector3d& M, bool switch_h,
                                      int& h, int& sign) const {
  const Eigen::Quaterniond lambda = normalized_unit(lambda_in, "lambda");
  const Eigen::Quaterniond lp = normalized_unit(program.lambda, "program lambda");
  require_finite(omega_x, "omega_x");
  require_finite(program.omega_z, "program omega_z");
  require_finite(program.eps_z, "program eps_z");
  require_finite(M, "M");
  const Eigen::Quaterniond nu = lp.conjugate() * lambda;               // ν* = λ̄°∘λ
  const Eigen::Vector3d omega_r = rotate_by_conjugate(nu, program.omega_z);  // ν̄*∘ω_Z°∘ν*
  const Eigen::Vector3d delta = omega_x - omega_r;                     // Δω_X
  const Eigen::Vector3d omega_r_dot = rotate_by_conjugate(nu, program.eps_z) - delta.cross(omega_r);
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  switch (kind_) {
    case BaselineKind::quaternion_pd:
      sign = nu.w() >= 0 ? 1 : -1;
      position = sign * nu.vec();
      break;
    case BaselineKind::hysteretic_quaternion_pd:
      if (switch_h && h * nu.w() < -hysteresis_) h = nu.w() >= 0 ? 1 : -1;
      sign = h;
      position = sign * nu.vec();
      break;
    case BaselineKind::mrp_pd: {
      Eigen::Vector3d sigma = nu.vec() / (1 + nu.w());
      if (!(1 + nu.w() > 0) || sigma.squaredNorm() > 1) {  // the shadow set −σ/|σ|² = −q_v/(1 − q0)
        sigma = -nu.vec() / (1 - nu.w());
        sign = -1;
      }
      position = sigma;
      break;
    }
  }
  const Eigen::Vector3d u = position_gain_ * position + rate_gain_ * delta;
  const Eigen::Matrix3d& J = inertia_.matrix();
  const Eigen::Vector3d U = J * (omega_r_dot - u) + omega_x.cross(J * omega_x) - M;
  if (!U.allFinite()) throw std::invalid_argument("baseline " + std::string(to_string(kind_)) + ": torque not finite at omega_x = " + format_vector(omega_x));
  return U;
}

}  // namespace etalon
