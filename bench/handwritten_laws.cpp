#include "bench/handwritten_laws.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstring>

namespace etalon::bench {
namespace {

using generated::LawInputs;
using generated::LawOutputs;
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

const std::vector<HandwrittenLaw> laws = {
    {"law_2_11", "(5.13), (5.5), (5.6)", &law_2_11},
    {"law_2_12", "(5.14), (5.11), (5.12)", &law_2_12},
    {"law_2_13", "(5.15), (5.5), (5.6)", &law_2_13},
    {"law_2_14", "(5.16), (5.11), (5.12)", &law_2_14},
    {"law_2_22_2_23", "(2.22), (2.23), (2.8), (2.9)", &law_2_22_2_23},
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
