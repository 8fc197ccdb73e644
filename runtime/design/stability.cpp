#include "etalon/runtime/design/stability.hpp"

#include "etalon/runtime/flight/require.hpp"

// Why the quartic: s²E + s m(p) + m(q) = m(x(s)) with the quaternion x(s) = s² + s p + q, and
// m(x)ᵀ m(x) = ‖x‖ E, so det = ‖x(s)‖² with
// ‖x(s)‖ = (s² + p0 s + q0)² + |s p_v + q_v|² = s⁴ + 2p0 s³ + (2q0 + ‖p‖) s² + 2(p·q) s + ‖q‖.
//
// (3.15) is in fact also necessary: f(0) = −a2 a² < 0 under (3.14) and f has a single, simple
// positive root r (see quaternion_roots.cpp), so f(p0²/4) > 0 ⟺ r < p0²/4 ⟺ (with p0 > 0) both
// z_i0 = ±r^{1/2} − p0/2 < 0. Where (3.14) fails the same holds case by case (a = 0: f(r)/r changes
// sign once; d = 0: z_i0 = −p0/2 or f(r)/r has one positive root). The tests count, rather than
// assume, whether (3.15) ever misses a stable pair.

namespace etalon {

CharacteristicQuartic characteristic_quartic(const Eigen::Vector4d& p, const Eigen::Vector4d& q) {
  require_finite(p, "p");
  require_finite(q, "q");
  return {2.0 * p[0], 2.0 * q[0] + p.squaredNorm(), 2.0 * p.dot(q), q.squaredNorm()};
}

HurwitzDeterminants hurwitz_determinants(const CharacteristicQuartic& k) {
  const double d2 = k.k3 * k.k2 - k.k1;
  const double d3 = k.k1 * d2 - k.k3 * k.k3 * k.k0;
  return {k.k3, d2, d3, k.k0 * d3};
}

double sufficient_3_15_lhs(const Eigen::Vector4d& p, const Eigen::Vector4d& q) {
  require_finite(p, "p");
  require_finite(q, "q");
  const double p0 = p[0], q0 = q[0];
  const double ac = p.tail<3>().dot(q.tail<3>());  // a c
  const double aa = p.tail<3>().squaredNorm();     // a²
  const double bbcc = q.tail<3>().squaredNorm();   // b² + c²
  const double p02 = p0 * p0;
  return q0 * p02 * p02 + ac * p02 * p0 + (aa * q0 - bbcc) * p02 + aa * ac * p0 - ac * ac;
}

StabilityVerdict stability_tests(const Eigen::Vector4d& p, const Eigen::Vector4d& q,
                                 const QuaternionRoots& roots) {
  StabilityVerdict v;
  v.roots = roots.z1[0] < 0.0 && roots.z2[0] < 0.0;
  const HurwitzDeterminants h = hurwitz_determinants(characteristic_quartic(p, q));
  v.routh_hurwitz = h.d1 > 0.0 && h.d2 > 0.0 && h.d3 > 0.0;  // as printed after (3.14)
  v.sufficient_3_15 = p[0] > 0.0 && sufficient_3_15_lhs(p, q) > 0.0;
  return v;
}

StabilityVerdict stability_tests(const Eigen::Vector4d& p, const Eigen::Vector4d& q) {
  return stability_tests(p, q, quaternion_roots(p, q));
}

Eigen::Matrix4d left_product_matrix(const Eigen::Vector4d& x) {
  Eigen::Matrix4d m;
  m << x[0], -x[1], -x[2], -x[3],  //
      x[1], x[0], -x[3], x[2],     //
      x[2], x[3], x[0], -x[1],     //
      x[3], -x[2], x[1], x[0];
  return m;
}

Eigen::Matrix<double, 8, 8> first_order_matrix(const Eigen::Vector4d& p, const Eigen::Vector4d& q) {
  require_finite(p, "p");
  require_finite(q, "q");
  Eigen::Matrix<double, 8, 8> A = Eigen::Matrix<double, 8, 8>::Zero();
  A.topRightCorner<4, 4>().setIdentity();
  A.bottomLeftCorner<4, 4>() = -left_product_matrix(q);
  A.bottomRightCorner<4, 4>() = -left_product_matrix(p);
  return A;
}

}  // namespace etalon
