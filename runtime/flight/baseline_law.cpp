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
    case BaselineKind::mrp_pd_j_scaled: return "mrp_pd_j_scaled";
    case BaselineKind::basilisk_mrp_pd: return "basilisk_mrp_pd";
  }
  return "unknown";
}

std::optional<BaselineKind> baseline_kind(const std::string& name) {
  for (BaselineKind k : baseline_kinds)
    if (name == to_string(k)) return k;
  return std::nullopt;
}

std::string baseline_names() {
  std::string names;
  for (BaselineKind k : baseline_kinds) names += (names.empty() ? "" : ", ") + std::string(to_string(k));
  return names;
}

BaselineLaw::BaselineLaw(BaselineKind kind, double zeta, double omega_n, const InertiaTensor& inertia,
                         double hysteresis)
    : kind_(kind), inertia_(inertia), position_gain_(0), rate_gain_(0), hysteresis_(hysteresis) {
  require_positive(zeta, "zeta");
  require_positive(omega_n, "omega_n");
  if (!(hysteresis >= 0 && hysteresis < 1))
    throw std::invalid_argument("hysteresis width must be in [0, 1), got " + format_number(hysteresis));
  // The small-angle linearization: q_v ≈ θ/2 (quaternion), σ ≈ θ/4 (MRP); Basilisk's scalar gains
  // carry the largest principal moment I3.
  const bool mrp = kind == BaselineKind::mrp_pd_j_scaled || kind == BaselineKind::basilisk_mrp_pd;
  const double moment = kind == BaselineKind::basilisk_mrp_pd ? inertia.principal_moments()[2] : 1.0;
  position_gain_ = (mrp ? 4.0 : 2.0) * omega_n * omega_n * moment;
  rate_gain_ = 2 * zeta * omega_n * moment;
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
  return sign * nu.w() + (kind_ == BaselineKind::hysteretic_quaternion_pd ? hysteresis_ : 0.0);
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
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  switch (kind_) {
    case BaselineKind::quaternion_pd:
      sign = forced != 0 ? forced : nu.w() >= 0 ? 1 : -1;
      position = sign * nu.vec();
      break;
    case BaselineKind::hysteretic_quaternion_pd:
      if (switch_h && h * nu.w() < -hysteresis_) h = nu.w() >= 0 ? 1 : -1;
      sign = forced != 0 ? forced : h;
      position = sign * nu.vec();
      break;
    case BaselineKind::mrp_pd_j_scaled:
    case BaselineKind::basilisk_mrp_pd: {
      Eigen::Vector3d sigma = nu.vec() / (1 + nu.w());
      if (forced == -1 || (forced == 0 && (!(1 + nu.w() > 0) || sigma.squaredNorm() > 1))) {  // the shadow set −σ/|σ|² = −q_v/(1 − q0)
        sigma = -nu.vec() / (1 - nu.w());
        sign = -1;
      }
      position = sigma;
      break;
    }
  }
  const Eigen::Vector3d u = position_gain_ * position + rate_gain_ * delta;
  const Eigen::Matrix3d& J = inertia_.matrix();
  // Basilisk's mrpPD: −K σ − P Δω_X + ω_r × J ω_X + J (ε_r − ω_X × ω_r) − M_X, its gains not scaled
  // by J and its gyroscopic term on ω_r; the others: J (ω̇_r − u) + ω_X × J ω_X − M_X.
  const Eigen::Vector3d U = kind_ == BaselineKind::basilisk_mrp_pd
                                ? (-u + omega_r.cross(J * omega_x) + J * (eps_r - omega_x.cross(omega_r)) - M).eval()
                                : (J * (omega_r_dot - u) + omega_x.cross(J * omega_x) - M).eval();
  if (!U.allFinite()) throw std::invalid_argument("baseline " + std::string(to_string(kind_)) + ": torque not finite at omega_x = " + format_vector(omega_x));
  return U;
}

}  // namespace etalon
