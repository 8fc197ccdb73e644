#include "etalon/runtime/flight/reference_program.hpp"

#include "etalon/runtime/flight/hermite_interpolation.hpp"
#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/flight/require.hpp"

#include <Eigen/LU>

#include <cmath>
#include <stdexcept>
#include <string>

namespace etalon {

namespace {

void require_state(const ProgramState& s, const std::string& name) {
  require_unit(s.lambda, (name + " attitude").c_str());
  require_finite(s.omega_z, (name + " rate").c_str());
}

// Plane Euler rotation at the boundary rate outside [t_a, t_b] (ε_Z° = 0).
ProgramSample turning(const ProgramState& s, double tau) {
  return {s.lambda * rotation_increment(s.omega_z, tau), s.omega_z, Eigen::Vector3d::Zero()};
}

// M(Θ) ω = 2Θ̇ with M = E + K(Θ) + ΘΘᵀ: the Gibbs-vector kinematics that (4.1) gives,
// Θ̇ = ½(ω + Θ × ω + Θ(Θ·ω)).
Eigen::Matrix3d gibbs_kinematics(const Eigen::Vector3d& th) {
  Eigen::Matrix3d K;
  K << 0, -th.z(), th.y(), th.z(), 0, -th.x(), -th.y(), th.x(), 0;
  return Eigen::Matrix3d::Identity() + K + th * th.transpose();
}

// Θ̈ of a rotation at constant ω (ε_Z° = 0): d/dt ½ M(Θ) ω = ½ (K(Θ̇) + Θ̇Θᵀ + ΘΘ̇ᵀ) ω.
Eigen::Vector3d gibbs_acceleration_at_constant_rate(const Eigen::Vector3d& th, const Eigen::Vector3d& th_dot,
                                                     const Eigen::Vector3d& omega) {
  return 0.5 * (th_dot.cross(omega) + th_dot * th.dot(omega) + th * th_dot.dot(omega));
}

// u° of (4.4) and U° of (4.5) on the path: the program's own reference form solved for its control.
Eigen::Vector3d gibbs_control(const HermiteValue<Eigen::Vector3d>& h, double p, double q) {
  return h.x_ddot + p * h.x_dot + q * h.x;
}

Eigen::Vector4d quaternion_control(const HermiteValue<Eigen::Vector4d>& h, const Eigen::Vector4d& p,
                                   const Eigen::Vector4d& q) {
  return h.x_ddot + quaternion_product(h.x_dot, p) + quaternion_product(h.x - Eigen::Vector4d(1, 0, 0, 0), q);
}

}  // namespace

GibbsReferenceProgram::GibbsReferenceProgram(const ProgramState& from, const ProgramState& to,
                                             double duration, double p, double q, double t0)
    : from_(from), to_(to),
      T_(require_positive(duration, "reference program duration T")),
      p_(require_finite(p, "reference program p")),
      q_(require_finite(q, "reference program q")),
      t0_(require_finite(t0, "reference program t0")) {
  require_state(from_, "reference program initial");
  require_state(to_, "reference program final");
  for (ProgramState* s : {&from_, &to_}) {
    s->lambda.normalize();
    if (s->lambda.w() < 0) s->lambda.coeffs() *= -1;
    if (!(s->lambda.w() >= min_scalar_part))
      throw std::invalid_argument(
          std::string("(4.4) reference program: the Gibbs vector of the ") +
          (s == &from_ ? "initial" : "final") + " attitude is undefined or too large (|lambda0| = " +
          format_number(s->lambda.w()) + " < " + format_number(min_scalar_part) +
          ", a turn of nearly 180 deg from xi)");
  }
  theta_a_ = from_.lambda.vec() / from_.lambda.w();
  theta_b_ = to_.lambda.vec() / to_.lambda.w();
  theta_dot_a_ = 0.5 * gibbs_kinematics(theta_a_) * from_.omega_z;
  theta_dot_b_ = 0.5 * gibbs_kinematics(theta_b_) * to_.omega_z;
  theta_ddot_a_ = gibbs_acceleration_at_constant_rate(theta_a_, theta_dot_a_, from_.omega_z);
  theta_ddot_b_ = gibbs_acceleration_at_constant_rate(theta_b_, theta_dot_b_, to_.omega_z);
}

HermiteValue<Eigen::Vector3d> GibbsReferenceProgram::path(double t) const {
  return quintic_hermite<Eigen::Vector3d>(t0_, theta_a_, theta_dot_a_, theta_ddot_a_, t0_ + T_,
                                          theta_b_, theta_dot_b_, theta_ddot_b_, t);
}

ProgramSample GibbsReferenceProgram::at(double t) const {
  require_finite(t, "t");
  if (t < t0_) return turning(from_, t - t0_);
  if (t > t0_ + T_) return turning(to_, t - t0_ - T_);
  const HermiteValue<Eigen::Vector3d> h = path(t);
  const Eigen::Vector3d& th = h.x;
  const double n2 = 1 + th.squaredNorm();
  const Eigen::Vector3d omega = gibbs_kinematics(th).lu().solve(2 * h.x_dot);
  const Eigen::Vector3d u = gibbs_control(h, p_, q_);  // (4.4)
  const Eigen::Vector3d eps = -2 * q_ / n2 * th - (p_ + th.dot(omega)) * omega +
                              2 / n2 * (u - th.cross(u));  // the printed ε_Z° after (4.4)
  const double c = 1 / std::sqrt(n2);
  return {make_quaternion(c, c * th), omega, eps};
}

Eigen::Vector3d GibbsReferenceProgram::control(double t) const {
  require_finite(t, "t");
  if (t < t0_ || t > t0_ + T_) return Eigen::Vector3d::Zero();
  return gibbs_control(path(t), p_, q_);
}

QuaternionReferenceProgram::QuaternionReferenceProgram(const ProgramState& from,
                                                       const ProgramState& to, double duration,
                                                       const Eigen::Vector4d& p,
                                                       const Eigen::Vector4d& q, double t0)
    : from_(from), to_(to),
      T_(require_positive(duration, "reference program duration T")),
      p_(require_finite(p, "reference program p")),
      q_(require_finite(q, "reference program q")),
      t0_(require_finite(t0, "reference program t0")) {
  require_state(from_, "reference program initial");
  require_state(to_, "reference program final");
  from_.lambda.normalize();
  to_.lambda.normalize();
  if (from_.lambda.dot(to_.lambda) < 0) to_.lambda.coeffs() *= -1;  // the shorter way
  n_a_ = to_vector4(from_.lambda);
  n_b_ = to_vector4(to_.lambda);
  n_dot_a_ = 0.5 * to_vector4(from_.lambda * pure(from_.omega_z));  // 2Ṅ = N∘Ω, ω0° = 0
  n_dot_b_ = 0.5 * to_vector4(to_.lambda * pure(to_.omega_z));
  // N̈ = ½ Ṅ∘Ω = ¼ N∘ω∘ω at constant rate (ε_Z° = 0, ω0° = 0).
  n_ddot_a_ = 0.25 * to_vector4(from_.lambda * pure(from_.omega_z) * pure(from_.omega_z));
  n_ddot_b_ = 0.25 * to_vector4(to_.lambda * pure(to_.omega_z) * pure(to_.omega_z));
  double smallest = 1, where = t0_;
  for (int i = 0; i <= 1000; ++i) {
    const double t = t0_ + T_ * i / 1000.0;
    const double n = path(t).x.norm();
    if (n < smallest) smallest = n, where = t;
  }
  if (!(smallest >= min_tensor))
    throw std::invalid_argument("(4.5) reference program: the path N(t) passes within |N| = " +
                                format_number(smallest) + " of 0 at t = " + format_number(where) +
                                " (below " + format_number(min_tensor) +
                                "); the rates are too large for T = " + format_number(T_) +
                                " s, choose a longer T");
}

HermiteValue<Eigen::Vector4d> QuaternionReferenceProgram::path(double t) const {
  return quintic_hermite<Eigen::Vector4d>(t0_, n_a_, n_dot_a_, n_ddot_a_, t0_ + T_, n_b_, n_dot_b_,
                                          n_ddot_b_, t);
}

ProgramSample QuaternionReferenceProgram::at(double t) const {
  require_finite(t, "t");
  if (t < t0_) return turning(from_, t - t0_);
  if (t > t0_ + T_) return turning(to_, t - t0_ - T_);
  const HermiteValue<Eigen::Vector4d> h = path(t);
  const Eigen::Vector4d& N = h.x;
  const Eigen::Vector4d N_inv = quaternion_inverse(N);
  const Eigen::Vector4d Omega = 2 * quaternion_product(N_inv, h.x_dot);  // 2Ṅ = N∘Ω_Z°
  const Eigen::Vector4d one(1, 0, 0, 0);
  const Eigen::Vector4d U = quaternion_control(h, p_, q_);  // (4.5)
  const Eigen::Vector4d E = -2 * quaternion_product(one - N_inv, q_) - quaternion_product(Omega, p_) -
                            0.5 * quaternion_product(Omega, Omega) +
                            2 * quaternion_product(N_inv, U);  // printed E_Z°
  return {from_vector4(N / N.norm()), Omega.tail<3>(), E.tail<3>()};
}

Eigen::Vector4d QuaternionReferenceProgram::control(double t) const {
  require_finite(t, "t");
  if (t < t0_ || t > t0_ + T_) return Eigen::Vector4d::Zero();
  return quaternion_control(path(t), p_, q_);
}

}  // namespace etalon
