#pragma once
// Asymptotic stability of μ = μ̇ = 0 for (1.7) with quaternion gains p, q (sec. 3.2), three ways:
// the roots (z10 < 0 and z20 < 0), the printed Routh–Hurwitz conditions for the quartic whose square
// is the characteristic polynomial of (1.11), and the sufficient condition (3.15).
#include "etalon/runtime/design/quaternion_roots.hpp"

#include <Eigen/Core>

namespace etalon {

// det(s²E + s m(p) + m(q)) = [s⁴ + k3 s³ + k2 s² + k1 s + k0]² with
// k3 = 2p0, k2 = 2q0 + ‖p‖, k1 = 2(p·q) (4-D dot product), k0 = ‖q‖ (‖·‖ the paper's norm, a sum
// of squares). Proved symbolically in symbolic/characteristic_polynomial.
struct CharacteristicQuartic {
  double k3, k2, k1, k0;
};
CharacteristicQuartic characteristic_quartic(const Eigen::Vector4d& p, const Eigen::Vector4d& q);

// Hurwitz determinants of the quartic: D1 = k3, D2 = k3 k2 − k1, D3 = k1 D2 − k3² k0, D4 = k0 D3.
// The printed conditions are D1 > 0, D2 > 0, D3 > 0; D4 > 0 (i.e. k0 = ‖q‖ > 0) is not printed
// but follows: D3 > 0 forces k1 ≠ 0, hence q ≠ 0.
struct HurwitzDeterminants {
  double d1, d2, d3, d4;
};
HurwitzDeterminants hurwitz_determinants(const CharacteristicQuartic& k);

// Left-hand side of (3.15), frame-free: with a c = p_v·q_v, a² = |p_v|², b² + c² = |q_v|² it is
// q0 p0⁴ + (p_v·q_v) p0³ + (|p_v|² q0 − |q_v|²) p0² + |p_v|² (p_v·q_v) p0 − (p_v·q_v)²
// (= f(p0²/4) of the cubic (3.11)).
double sufficient_3_15_lhs(const Eigen::Vector4d& p, const Eigen::Vector4d& q);

struct StabilityVerdict {
  bool roots = false;            // z10 < 0 and z20 < 0
  bool routh_hurwitz = false;    // p0 > 0, D2 > 0, D3 > 0 as printed after (3.14)
  bool sufficient_3_15 = false;  // p0 > 0 and (3.15)
};

// p, q finite, else std::invalid_argument naming the bad one. An unstable pair is a verdict.
StabilityVerdict stability_tests(const Eigen::Vector4d& p, const Eigen::Vector4d& q);
// The same from roots already computed for this (p, q).
StabilityVerdict stability_tests(const Eigen::Vector4d& p, const Eigen::Vector4d& q,
                                 const QuaternionRoots& roots);

// m(x) of (1.13): m(x) y = x∘y.
Eigen::Matrix4d left_product_matrix(const Eigen::Vector4d& x);

// The first-order form x = (μ, μ̇) of (1.11): ẋ = A x, A = [[0, E], [−m(q), −m(p)]].
Eigen::Matrix<double, 8, 8> first_order_matrix(const Eigen::Vector4d& p, const Eigen::Vector4d& q);

}  // namespace etalon
