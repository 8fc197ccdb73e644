#include "etalon/runtime/flight/baseline_law.hpp"

#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/flight/require.hpp"

#include <cmath>
#include <stdexcept>

namespace etalon {

BaselineLaw::BaselineLaw(const Baseline& baseline, double zeta, double omega_n, const InertiaTensor& inertia,
                         double hysteresis)
    : baseline_(&baseline), inertia_(inertia), hysteresis_(hysteresis) {
  require_positive(zeta, "zeta");
  require_positive(omega_n, "omega_n");
  if (!(hysteresis >= 0 && hysteresis < 1))
    throw std::invalid_argument("hysteresis width must be in [0, 1), got " + format_number(hysteresis));
  gains_ = baseline.gains(zeta, omega_n, inertia);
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

double BaselineLaw::sign_margin(const Eigen::Quaterniond& lambda, const ProgramSample& program, int sign) const {
  const Eigen::Quaterniond nu = normalized_unit(program.lambda, "program lambda").conjugate() *
                                normalized_unit(lambda, "lambda");
  return baseline_->sign_margin(nu, sign, hysteresis_);
}

Eigen::Vector3d BaselineLaw::torque_on_branch(const Eigen::Quaterniond& lambda, const Eigen::Vector3d& omega_x,
                                              const ProgramSample& program, const Eigen::Vector3d& M, int sign) const {
  if (sign != 1 && sign != -1) throw std::invalid_argument("baseline branch sign must be +1 or -1, got " + std::to_string(sign));
  int h = sign, used = sign;
  return evaluate(lambda, omega_x, program, M, false, h, used, sign);
}

Eigen::Vector3d BaselineLaw::evaluate(const Eigen::Quaterniond& lambda_in, const Eigen::Vector3d& omega_x,
                                      const ProgramSample& program, const Eigen::Vector3d& M, bool switch_h,
                                      int& h, int& sign, int forced) const {
  const Eigen::Quaterniond lambda = normalized_unit(lambda_in, "lambda");
  const Eigen::Quaterniond lp = normalized_unit(program.lambda, "program lambda");
  require_finite(omega_x, "omega_x");
  require_finite(program.omega_z, "program omega_z");
  require_finite(program.eps_z, "program eps_z");
  require_finite(M, "M");
  const Eigen::Quaterniond nu = lp.conjugate() * lambda;               // ν* = λ̄°∘λ
  const Eigen::Vector3d omega_r = rotate_by_conjugate(nu, program.omega_z);  // ν̄*∘ω_Z°∘ν*
  const Eigen::Vector3d delta = omega_x - omega_r;                     // Δω_X
  const Eigen::Vector3d eps_r = rotate_by_conjugate(nu, program.eps_z);  // ε_r = ν̄*∘ε_Z°∘ν*
  const Eigen::Vector3d omega_r_dot = eps_r - delta.cross(omega_r);    // ε_r − Δω_X × ω_r
  if (switch_h) h = baseline_->switched_memory(nu, h, hysteresis_);
  sign = forced != 0 ? forced : baseline_->sign(nu, h);
  const Eigen::Vector3d U = baseline_->torque_on_branch(BaselineErrors{nu, omega_x, omega_r, delta, eps_r, omega_r_dot, M},
                                                        gains_, inertia_.matrix(), sign);
  if (!U.allFinite()) throw std::invalid_argument("baseline " + baseline_->id() + ": torque not finite at omega_x = " + format_vector(omega_x));
  return U;
}

}  // namespace etalon
