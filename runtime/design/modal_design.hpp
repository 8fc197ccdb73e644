#pragma once
// Modal design (sec. 3.2, "modal control"): gains from chosen roots or eigenvalues.
// Quaternion gains of (1.7): the p, q whose equation (3.9) has exactly the roots z1, z2.
// Matrix gains of (1.1)/(1.2): diagonal P0, Q0 (and optionally the skew parts K(p_v), K(q_v)) whose
// 6×6 first-order system has exactly the chosen eigenvalues.
#include <Eigen/Core>

#include <array>
#include <complex>

namespace etalon {

struct QuaternionGainPair {
  Eigen::Vector4d p, q;  // scalar first
};

// From z1² + p∘z1 + q = 0 = z2² + p∘z2 + q: p∘(z1 − z2) = z2² − z1², so
// p = (z2² − z1²)∘(z1 − z2)⁻¹ and q = −z1² − p∘z1.
// Throws std::invalid_argument (naming z1, z2) unless both are finite and not similar: similar roots
// (equal scalar parts and equal |z_v|, z1 = z2 included) give real p, q, whose roots fill a whole
// sphere, so no quadratic has exactly those two roots. Otherwise the roots of the result are
// exactly {z1, z2}: if p or q is not real each similarity class holds at most one root (a whole
// class of roots forces p = −2 z0 and then q real), and at most two classes hold roots; if p, q come
// out real, z1, z2 are two distinct real numbers, the only roots of a real quadratic with p0² > 4q0.
// Equalities are tested to a relative 1e-12 (decimal specifications are rarely exact).
QuaternionGainPair gains_from_roots(const Eigen::Vector4d& z1, const Eigen::Vector4d& z2);

// Gains of (1.1) ÿ + P0 ẏ + K(p_v) ẏ + Q0 y + K(q_v) y = 0 and of (1.2) (with −K(p_v), −K(q_v)).
// P0, Q0 hold the diagonals; K(v) y = v × y.
struct MatrixGains {
  Eigen::Vector3d P0 = Eigen::Vector3d::Zero(), Q0 = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_v = Eigen::Vector3d::Zero(), q_v = Eigen::Vector3d::Zero();
};
enum class MatrixForm { form_1_1, form_1_2 };

// x = (y, ẏ): ẋ = A x, A = [[0, E], [−(Q0 ± K(q_v)), −(P0 ± K(p_v))]], + for (1.1), − for (1.2).
Eigen::Matrix<double, 6, 6> first_order_matrix(const MatrixGains& gains, MatrixForm form);

// Two eigenvalues of one second-order mode: both real, or a complex-conjugate pair.
struct EigenvaluePair {
  std::complex<double> first, second;
};

// Per axis k, no skew parts: λ² + P0k λ + Q0k = (λ − first)(λ − second), so
// P0k = −(first + second), Q0k = first·second. Throws std::invalid_argument naming the axis and the
// pair unless finite and real-or-conjugate (real gains cannot place anything else).
MatrixGains diagonal_gains(const std::array<EigenvaluePair, 3>& axes);
// Per axis damping ratio ζ and natural frequency ωn > 0: P0k = 2 ζk ωnk, Q0k = ωnk².
MatrixGains diagonal_gains_from_damping(const Eigen::Vector3d& zeta, const Eigen::Vector3d& omega_n);

// Axisymmetric P0 = p0 E, Q0 = q0 E with skew parts. Then
// det(λ²E + λ(P0 + K(p_v)) + Q0 + K(q_v)) = g(λ)[g(λ)² + |λ p_v + q_v|²], g = λ² + p0 λ + q0,
// the same for (1.2): `axial` fixes g, the pairs `mode1`, `mode2` are the roots of the quartic
// g² + |λ p_v + q_v|² (the quaternion quartic of (p0 + p_v, q0 + q_v)). The trace forces
// sum(mode1) + sum(mode2) = 2 sum(axial), and |λ p_v + q_v|² must be a non-negative quadratic.
// Throws std::invalid_argument naming the violated condition and the values otherwise.
MatrixGains skew_gains(const EigenvaluePair& axial, const EigenvaluePair& mode1,
                       const EigenvaluePair& mode2);

}  // namespace etalon
