#include "bench/handwritten_laws.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/LU>

#include <cstring>

namespace etalon::bench {
namespace {

using generated::LawInputs;
using generated::LawOutputs;
using Eigen::Matrix3d;
using Eigen::Quaterniond;
using Eigen::Vector3d;

Quaterniond quat(const double* q) { return Quaterniond(q[0], q[1], q[2], q[3]); }
Vector3d vec(const double* v) { return Vector3d(v[0], v[1], v[2]); }

Eigen::Matrix3d inertia(const double* J) {   // J11 J22 J33 J12 J13 J23
  Eigen::Matrix3d m;
  m << J[0], J[3], J[4], J[3], J[1], J[5], J[4], J[5], J[2];
  return m;
}

// ā∘v∘a for a vector v: Eigen's q * v rotates by q, i.e. q∘v∘q̄; here q = ā.
Vector3d conj_rotate(const Quaterniond& a, const Vector3d& v) { return a.conjugate() * v; }

// The common ending: (5.6)/(5.12), (2.9) U_X = J ε_X + ω_X × J ω_X − M_X.
void finish(const LawInputs& in, const Vector3d& eps, LawOutputs* out) {
  const Eigen::Matrix3d J = inertia(in.J);
  const Vector3d w = vec(in.omega_x);
  const Vector3d u = J * eps + w.cross(J * w) - vec(in.M);
  for (int i = 0; i < 3; ++i) out->eps_x[i] = eps[i], out->torque[i] = u[i];
}

// ν* = λ̄°∘λ (5.2)/(5.8).
Quaterniond nu_star(const LawInputs& in) { return quat(in.lambda_p).conjugate() * quat(in.lambda); }

// Quaternion arithmetic Eigen leaves out: sums and real multiples (coefficients, any order), and a
// vector as a quaternion with zero scalar part.
Quaterniond plus(const Quaterniond& a, const Quaterniond& b) {
  return Quaterniond(a.coeffs() + b.coeffs());
}
Quaterniond minus(const Quaterniond& a, const Quaterniond& b) {
  return Quaterniond(a.coeffs() - b.coeffs());
}
Quaterniond times(double k, const Quaterniond& a) { return Quaterniond(k * a.coeffs()); }
Quaterniond pure(const Vector3d& v) { return Quaterniond(0, v.x(), v.y(), v.z()); }

// K(x): K(x) y = x × y.
Matrix3d skew(const Vector3d& x) {
  Matrix3d k;
  k << 0, -x.z(), x.y(), x.z(), 0, -x.x(), -x.y(), x.x(), 0;
  return k;
}

// The matrix gains of (1.1), P0 + K(p_v) and Q0 + K(q_v) (sign +1), or of (1.2), P0* − K(p_v*) and
// Q0* − K(q_v*) (sign −1); packed p0[3] p_v[3] q0[3] q_v[3].
struct MatrixGains {
  Matrix3d P, Q;
};
MatrixGains matrix_gains(const double* g, double sign) {
  return {Matrix3d(vec(g).asDiagonal()) + sign * skew(vec(g + 3)),
          Matrix3d(vec(g + 6).asDiagonal()) + sign * skew(vec(g + 9))};
}

// The 3-D error variable x of (1.1)/(1.2) has ẍ = A u + b, u the control (δu_ξ or Δu_X): the
// control that makes ẍ + P ẋ + Q x = 0, u = A⁻¹(−P ẋ − Q x − b) (Eigen's closed-form 3×3 inverse).
Vector3d reference_form_control(const Matrix3d& A, const Vector3d& b, const MatrixGains& k,
                                const Vector3d& x, const Vector3d& x_dot) {
  return A.inverse() * (-k.P * x_dot - k.Q * x - b);
}

// Θ = e_v/e0 of an error quaternion e (ν or ν*), Θ̇ from ė, and the part of Θ̈ the control does not
// enter, from the part ë_free of ë it does not enter: Θ̈ = (ë_v − Θ ë0)/e0 − 2 (ė0/e0) Θ̇.
struct Gibbs {
  Vector3d theta, theta_dot, theta_ddot_free;
};
Gibbs gibbs(const Quaterniond& e, const Quaterniond& e_dot, const Quaterniond& e_ddot_free) {
  Gibbs g;
  g.theta = e.vec() / e.w();
  g.theta_dot = (e_dot.vec() - g.theta * e_dot.w()) / e.w();
  g.theta_ddot_free =
      (e_ddot_free.vec() - g.theta * e_ddot_free.w()) / e.w() - 2 * e_dot.w() / e.w() * g.theta_dot;
  return g;
}

// (5.1)-(5.6): δω_X = ω_X − ω_Z°; (5.3) ṡ, ω̇0; (5.4) δε_X; (5.5) ε_X = ε_Z° + δε_X.
void law_5_1_5_6(const LawInputs& in, const double* g, const double* st, LawOutputs* out) {
  const double p0 = g[0], q0 = g[1], s = st[0], w0 = st[1];
  const Quaterniond nu = nu_star(in);
  const Vector3d w = vec(in.omega_x);
  const Vector3d dw = w - vec(in.omega_z);
  out->state_rate[0] = -0.5 * w0 * s;
  out->state_rate[1] = -2 * q0 * (1 - s * nu.w()) - p0 * w0 + 0.5 * (dw.squaredNorm() - w0 * w0);
  const Vector3d deps = -2 * q0 * s * nu.vec() - (p0 + w0) * dw - w.cross(dw);
  finish(in, vec(in.eps_z) + deps, out);
}

// (5.7)-(5.12): Δω_X = ω_X − ν̄*∘ω_Z°∘ν*; (5.9); (5.10) Δε_X; (5.11) ε_X = ν̄*∘ε_Z°∘ν* + Δε_X.
void law_5_7_5_12(const LawInputs& in, const double* g, const double* st, LawOutputs* out) {
  const double p0 = g[0], q0 = g[1], s = st[0], w0 = st[1];
  const Quaterniond nu = nu_star(in);
  const Vector3d w = vec(in.omega_x);
  const Vector3d dw = w - conj_rotate(nu, vec(in.omega_z));
  out->state_rate[0] = -0.5 * w0 * s;
  out->state_rate[1] = -2 * q0 * (1 - s * nu.w()) - p0 * w0 + 0.5 * (dw.squaredNorm() - w0 * w0);
  const Vector3d deps = -2 * q0 * s * nu.vec() - (p0 + w0) * dw + w.cross(dw);
  finish(in, conj_rotate(nu, vec(in.eps_z)) + deps, out);
}

// (2.22)+(2.23), quaternion gains p*, q* (scalar first), Δ variant, then (2.8), (2.9).
void law_2_22_2_23(const LawInputs& in, const double* g, const double* st, LawOutputs* out) {
  const double p0 = g[0], q0 = g[4], s = st[0], w0 = st[1];
  const Vector3d pv(g[1], g[2], g[3]), qv(g[5], g[6], g[7]);
  const Quaterniond nu = nu_star(in);
  const Vector3d nv = nu.vec();
  const Vector3d w = vec(in.omega_x);
  const Vector3d dw = w - conj_rotate(nu, vec(in.omega_z));
  out->state_rate[0] = -0.5 * w0 * s;
  out->state_rate[1] = -2 * q0 * (1 - s * nu.w()) + 2 * qv.dot(nv) * s - p0 * w0 +
                       0.5 * (dw.squaredNorm() - w0 * w0) + pv.dot(dw);
  const Vector3d deps = -2 * (1 - s * nu.w()) * qv - 2 * s * (q0 * nv + nv.cross(qv)) - w0 * pv -
                        (p0 + w0) * dw + (pv + w).cross(dw);
  finish(in, conj_rotate(nu, vec(in.eps_z)) + deps, out);
}

// (5.13) for (2.11): δε_X = (½|δω|² − 2q0) ν*_v/ν0* − p0 δω_X − ω_X × δω_X, ε_X = ε_Z° + δε_X.
void law_2_11(const LawInputs& in, const double* g, const double*, LawOutputs* out) {
  const double p0 = g[0], q0 = g[1];
  const Quaterniond nu = nu_star(in);
  const Vector3d w = vec(in.omega_x);
  const Vector3d dw = w - vec(in.omega_z);
  const Vector3d deps = (0.5 * dw.squaredNorm() - 2 * q0) * nu.vec() / nu.w() - p0 * dw - w.cross(dw);
  finish(in, vec(in.eps_z) + deps, out);
}

// (5.14) for (2.12): Δε_X = (½|Δω|² − 2q0*) ν*_v/ν0* − p0* Δω_X + ω_X × Δω_X, then (5.11).
void law_2_12(const LawInputs& in, const double* g, const double*, LawOutputs* out) {
  const double p0 = g[0], q0 = g[1];
  const Quaterniond nu = nu_star(in);
  const Vector3d w = vec(in.omega_x);
  const Vector3d dw = w - conj_rotate(nu, vec(in.omega_z));
  const Vector3d deps = (0.5 * dw.squaredNorm() - 2 * q0) * nu.vec() / nu.w() - p0 * dw + w.cross(dw);
  finish(in, conj_rotate(nu, vec(in.eps_z)) + deps, out);
}

// (5.15) for (2.13): Θ_X = ν*_v/ν0*, 1 + cos φ = 2 ν0*²;
// δε_X = −q0 (1 + cos φ) Θ_X − (p0 + Θ_X·δω_X) δω_X − ω_X × δω_X.
void law_2_13(const LawInputs& in, const double* g, const double*, LawOutputs* out) {
  const double p0 = g[0], q0 = g[1];
  const Quaterniond nu = nu_star(in);
  const Vector3d theta = nu.vec() / nu.w();
  const double one_plus_cos = 2 * nu.w() * nu.w();
  const Vector3d w = vec(in.omega_x);
  const Vector3d dw = w - vec(in.omega_z);
  const Vector3d deps = -q0 * one_plus_cos * theta - (p0 + theta.dot(dw)) * dw - w.cross(dw);
  finish(in, vec(in.eps_z) + deps, out);
}

// (5.16) for (2.14): Δε_X = −q0* (1 + cos φ) Θ_X − (p0* + Θ_X·Δω_X) Δω_X + ω_X × Δω_X.
void law_2_14(const LawInputs& in, const double* g, const double*, LawOutputs* out) {
  const double p0 = g[0], q0 = g[1];
  const Quaterniond nu = nu_star(in);
  const Vector3d theta = nu.vec() / nu.w();
  const double one_plus_cos = 2 * nu.w() * nu.w();
  const Vector3d w = vec(in.omega_x);
  const Vector3d dw = w - conj_rotate(nu, vec(in.omega_z));
  const Vector3d deps = -q0 * one_plus_cos * theta - (p0 + theta.dot(dw)) * dw + w.cross(dw);
  finish(in, conj_rotate(nu, vec(in.eps_z)) + deps, out);
}

// The matrix-gain laws (2.1)-(2.4) print their control through C(v), S(Θ) of Part 1; the twins solve
// the reference form (1.1)/(1.2) for it instead, from the error kinematics (docs/math.md sec. 3).
//
// The error quaternion of a matrix law, its rate and the part of its second derivative without the
// control. δ variants: ν = λ∘λ̄°, δω_X = ω_X − ω_Z°, δω_ξ = λ∘δω_X∘λ̄; 2ν̇ = δω_ξ∘ν and
// d(δω_ξ)/dt = δu_ξ give 2ν̈ = δu_ξ∘ν + δω_ξ∘ν̇. Δ variants: ν* = λ̄°∘λ, Δω_X = ω_X − ν̄*∘ω_Z°∘ν*;
// 2ν̇* = ν*∘Δω_X and d(Δω_X)/dt = Δu_X give 2ν̈* = ν*∘Δu_X + ν̇*∘Δω_X.
struct ErrorKinematics {
  Quaterniond lambda;                             // λ (set by the δ variants, which turn δu_ξ back)
  Quaterniond nu, nu_dot, nu_ddot_free;           // nu_ddot_free: ½ δω_ξ∘ν̇ or ½ ν̇*∘Δω_X
  Vector3d w, dw;                                 // ω_X and the rate error δω_X or Δω_X
};

ErrorKinematics inertial_error(const LawInputs& in) {
  ErrorKinematics k;
  k.lambda = quat(in.lambda);
  k.nu = k.lambda * quat(in.lambda_p).conjugate();
  k.w = vec(in.omega_x);
  k.dw = k.w - vec(in.omega_z);
  const Vector3d dw_xi = k.lambda * k.dw;
  k.nu_dot = times(0.5, pure(dw_xi) * k.nu);
  k.nu_ddot_free = times(0.5, pure(dw_xi) * k.nu_dot);
  return k;
}

ErrorKinematics body_error(const LawInputs& in) {
  ErrorKinematics k;
  k.nu = nu_star(in);
  k.w = vec(in.omega_x);
  k.dw = k.w - conj_rotate(k.nu, vec(in.omega_z));
  k.nu_dot = times(0.5, k.nu * pure(k.dw));
  k.nu_ddot_free = times(0.5, k.nu_dot * pure(k.dw));
  return k;
}

// (2.1)+(2.5): y = ν_v, so ÿ = ½(ν0 E − K(ν_v)) δu_ξ + vec(nu_ddot_free); δu_ξ from (1.1); then
// (2.5) δε_X = λ̄∘δu_ξ∘λ − ω_X × δω_X, (2.7), (2.9).
void law_2_1_2_5(const LawInputs& in, const double* g, const double*, LawOutputs* out) {
  const ErrorKinematics k = inertial_error(in);
  const Matrix3d A = 0.5 * (k.nu.w() * Matrix3d::Identity() - skew(k.nu.vec()));
  const Vector3d u =
      reference_form_control(A, k.nu_ddot_free.vec(), matrix_gains(g, +1), k.nu.vec(), k.nu_dot.vec());
  const Vector3d deps = conj_rotate(k.lambda, u) - k.w.cross(k.dw);
  finish(in, vec(in.eps_z) + deps, out);
}

// (2.2)+(2.6): z = ν*_v, so z̈ = ½(ν0* E + K(ν*_v)) Δu_X + vec(nu_ddot_free); Δu_X from (1.2); then
// (2.6) Δε_X = Δu_X + ω_X × Δω_X, (2.8), (2.9).
void law_2_2_2_6(const LawInputs& in, const double* g, const double*, LawOutputs* out) {
  const ErrorKinematics k = body_error(in);
  const Matrix3d A = 0.5 * (k.nu.w() * Matrix3d::Identity() + skew(k.nu.vec()));
  const Vector3d u =
      reference_form_control(A, k.nu_ddot_free.vec(), matrix_gains(g, -1), k.nu.vec(), k.nu_dot.vec());
  const Vector3d deps = u + k.w.cross(k.dw);
  finish(in, conj_rotate(k.nu, vec(in.eps_z)) + deps, out);
}

// (2.3)+(2.5): y = Θ_ξ = ν_v/ν0, ν and δω_ξ as in (2.1). The part of 2ν̈ with δu_ξ, δu_ξ∘ν, enters
// Θ̈ as ½(E − K(Θ_ξ) + Θ_ξ Θ_ξᵀ) δu_ξ; δu_ξ from (1.1); then (2.5), (2.7), (2.9).
void law_2_3_2_5(const LawInputs& in, const double* g, const double*, LawOutputs* out) {
  const ErrorKinematics k = inertial_error(in);
  const Gibbs th = gibbs(k.nu, k.nu_dot, k.nu_ddot_free);
  const Matrix3d A =
      0.5 * (Matrix3d::Identity() - skew(th.theta) + th.theta * th.theta.transpose());
  const Vector3d u =
      reference_form_control(A, th.theta_ddot_free, matrix_gains(g, +1), th.theta, th.theta_dot);
  const Vector3d deps = conj_rotate(k.lambda, u) - k.w.cross(k.dw);
  finish(in, vec(in.eps_z) + deps, out);
}

// (2.4)+(2.6): z = Θ_X = ν*_v/ν0*, ν* and Δω_X as in (2.2). ν*∘Δu_X enters Θ̈ as
// ½(E + K(Θ_X) + Θ_X Θ_Xᵀ) Δu_X; Δu_X from (1.2); then (2.6), (2.8), (2.9).
void law_2_4_2_6(const LawInputs& in, const double* g, const double*, LawOutputs* out) {
  const ErrorKinematics k = body_error(in);
  const Gibbs th = gibbs(k.nu, k.nu_dot, k.nu_ddot_free);
  const Matrix3d A =
      0.5 * (Matrix3d::Identity() + skew(th.theta) + th.theta * th.theta.transpose());
  const Vector3d u =
      reference_form_control(A, th.theta_ddot_free, matrix_gains(g, -1), th.theta, th.theta_dot);
  const Vector3d deps = u + k.w.cross(k.dw);
  finish(in, conj_rotate(k.nu, vec(in.eps_z)) + deps, out);
}

// (2.17) as printed, quaternion gains p, q (scalar first), Λ = λ/s (s = |N*|⁻¹ (2.28), λ unit):
// δE_X = −2Λ⁻¹∘q∘(Λ − λ°) − Λ⁻¹∘p∘Λ∘δΩ_X + ½(|δω|² − ω0²) − ω0 δω_X − ω_X × δω_X,
// δΩ_X = ω0 + δω_X, δω_X = ω_X − ω_Z°. Its scalar part is ω̇0, its vector part δε_X; ṡ = −½ ω0 s
// from (2.21); then (2.7), (2.9).
void law_2_17(const LawInputs& in, const double* g, const double* st, LawOutputs* out) {
  const Quaterniond p = quat(g), q = quat(g + 4);
  const double s = st[0], w0 = st[1];
  const Quaterniond Lambda = times(1 / s, quat(in.lambda));
  const Quaterniond Lambda_inv = Lambda.inverse();
  const Vector3d w = vec(in.omega_x);
  const Vector3d dw = w - vec(in.omega_z);
  const Quaterniond dOmega(w0, dw.x(), dw.y(), dw.z());
  const Quaterniond position = times(-2, Lambda_inv * q * minus(Lambda, quat(in.lambda_p)));
  const Quaterniond rate = Lambda_inv * p * Lambda * dOmega;
  const Quaterniond norm(0.5 * (dw.squaredNorm() - w0 * w0), 0, 0, 0);
  const Quaterniond dE = minus(plus(minus(position, rate), norm), pure(w0 * dw + w.cross(dw)));
  out->state_rate[0] = -0.5 * w0 * s;
  out->state_rate[1] = dE.w();
  finish(in, vec(in.eps_z) + dE.vec(), out);
}

const std::vector<HandwrittenLaw> laws = {
    {"law_2_11", "(5.13), (5.5), (5.6)", &law_2_11},
    {"law_2_12", "(5.14), (5.11), (5.12)", &law_2_12},
    {"law_2_13", "(5.15), (5.5), (5.6)", &law_2_13},
    {"law_2_14", "(5.16), (5.11), (5.12)", &law_2_14},
    {"law_2_17", "(2.17), (2.21), (2.7), (2.9)", &law_2_17},
    {"law_2_1_2_5", "(1.1) for y = nu_v, (2.5), (2.7), (2.9)", &law_2_1_2_5},
    {"law_2_22_2_23", "(2.22), (2.23), (2.8), (2.9)", &law_2_22_2_23},
    {"law_2_2_2_6", "(1.2) for z = nu*_v, (2.6), (2.8), (2.9)", &law_2_2_2_6},
    {"law_2_3_2_5", "(1.1) for y = Theta_xi, (2.5), (2.7), (2.9)", &law_2_3_2_5},
    {"law_2_4_2_6", "(1.2) for z = Theta_X, (2.6), (2.8), (2.9)", &law_2_4_2_6},
    {"law_5_1_5_6", "(5.2)-(5.6)", &law_5_1_5_6},
    {"law_5_7_5_12", "(5.8)-(5.12)", &law_5_7_5_12},
};

}  // namespace

const std::vector<HandwrittenLaw>& handwritten_laws() { return laws; }

const HandwrittenLaw* find_handwritten(const char* id) {
  for (const auto& l : laws)
    if (std::strcmp(l.id, id) == 0) return &l;
  return nullptr;
}

}  // namespace etalon::bench
