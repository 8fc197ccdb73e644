#include "etalon/runtime/design/quaternion_roots.hpp"

#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/flight/require.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

// Derivation of (3.10)-(3.11), which agree with the print. In the canonical axes write z = z0 + z_v,
// u = z0 + p0/2. The vector part of (3.9) is (2z0 + p0) z_v + p_v × z_v = −(z0 p_v + q_v), i.e.
//   i1: 2u z1 = −(z0 a + c) = −(u a + d),  d = c − p0 a/2,
//   i2: 2u z2 − a z3 = −b,   i3: 2u z3 + a z2 = 0,
// so for u ≠ 0: z1 = −a/2 − d/(2u), z2 = −2u b/(4u² + a²), z3 = a b/(4u² + a²)  — (3.10) with
// u = ±r^{1/2} (z1 written through d: the printed −[(u − p0/2)a + c]/(2u) cancels when u is small).
// The scalar part z0² + p0 z0 − |z_v|² − a z1 + q0 = 0 becomes r + a1 − a2/(4r) − b²/(4r + a²) = 0,
// times 4r(4r + a²) the cubic (3.11) with a1, a2 of (3.12).
// f(0) = −a2 a² < 0 under (3.14), and f has exactly one positive root: by Descartes the only way to
// three sign changes is 4a1 + a² < 0 with a1 a² − b² − a2 > 0, but the first gives a1 a² ≤ −a⁴/4.
// Hence under (3.14) there are exactly two roots, with different scalar parts.
//
// When (3.14) fails:
// * a(c − p0 a/2) = 0 with a > 0 (d = 0): u = 0 is allowed too. Then z1 is free in i1, z2 = 0,
//   z3 = b/a, and the scalar part is z1² + a z1 + b²/a² + p0²/4 − q0 = 0, i.e. z1 = −a/2 ± δ^{1/2}
//   with δ = a1 − (b/a)². δ > 0: two roots with equal scalar parts −p0/2 (and f(r)/r has no positive
//   root); δ < 0: f(r)/r has one positive root and (3.10) holds; δ = 0: one repeated root
//   z = −p0/2 − (a/2) i1 + (b/a) i3.
// * a = 0, q_v ≠ 0: (3.10) holds with q_v on i1 and r the positive root of f(r)/(4r) = 4r² + 4a1 r − c²,
//   i.e. z = −p0/2 ± y with y² = p0²/4 − q: two distinct roots although (3.14) fails, so (3.14)
//   is sufficient for distinct roots but not necessary.
// * a = 0, q_v = 0 (real p, q): y² = p0²/4 − q0 = D has the roots ±D^{1/2} (D > 0), 0 (D = 0,
//   repeated), or the sphere y = (−D)^{1/2} n (D < 0).

namespace etalon {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// A unit vector normal to e (|e| = 1): e × (the axis e is least aligned with).
Eigen::Vector3d any_normal(const Eigen::Vector3d& e) {
  Eigen::Index k;
  e.cwiseAbs().minCoeff(&k);
  return e.cross(Eigen::Vector3d::Unit(k)).normalized();
}

// The unique positive root of 16 r³ + B r² + C r + D with D < 0: safeguarded Newton on [0, hi].
// Fujiwara's bound puts every root below hi. Newton keeps relative accuracy for tiny roots
// (r ~ a2 a² / |C| near the (3.14) boundary), where bisection from hi alone would be slow.
double positive_cubic_root(double B, double C, double D) {
  const auto f = [&](double r) { return ((16.0 * r + B) * r + C) * r + D; };
  const auto df = [&](double r) { return (48.0 * r + 2.0 * B) * r + C; };
  double lo = 0.0;
  double hi = 2.0 * std::max({std::abs(B) / 16.0, std::sqrt(std::abs(C) / 16.0),
                              std::cbrt(std::abs(D) / 32.0)});
  double x = hi;
  for (int it = 0; it < 400; ++it) {
    const double fx = f(x);
    if (fx == 0.0) return x;
    (fx < 0.0 ? lo : hi) = x;
    const double slope = df(x);
    double next = x - fx / slope;
    if (!(slope > 0.0) || !(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - x) <= 2.0 * kEps * next || hi - lo <= 2.0 * kEps * hi) return next;
    x = next;
  }
  return x;
}

// Positive root of 4r² + β r + γ with γ < 0 (one positive, one negative root), without cancellation.
double positive_quadratic_root(double beta, double gamma) {
  const double s = std::sqrt(beta * beta - 16.0 * gamma);
  return beta > 0.0 ? -2.0 * gamma / (beta + s) : (s - beta) / 8.0;
}

struct FrameRoots {
  Eigen::Vector4d z1, z2;
  RootStructure structure = RootStructure::distinct;
  double r = 0;
};

// (3.10) for u = ±r^{1/2} ≠ 0, in the canonical axes.
Eigen::Vector4d root_3_10(double u, double p0, double a, double b, double d) {
  const double den = 4.0 * u * u + a * a;
  return {u - 0.5 * p0, -0.5 * a - d / (2.0 * u), -2.0 * u * b / den, a * b / den};
}

FrameRoots frame_roots(double p0, double q0, const CanonicalFrame& fr) {
  const double a = fr.a, b = fr.b, c = fr.c;
  FrameRoots out;
  const auto from_r = [&](double r, double d) {
    out.r = r;
    const double u = std::sqrt(r);
    out.z1 = root_3_10(u, p0, a, b, d);
    out.z2 = root_3_10(-u, p0, a, b, d);
  };
  if (a == 0.0) {
    const double a1 = q0 - 0.25 * p0 * p0;  // (3.12) with a = 0
    if (c != 0.0) {
      from_r(positive_quadratic_root(4.0 * a1, -c * c), c);  // d = c when a = 0
      return out;
    }
    const double D = -a1;  // real p, q: y² = p0²/4 − q0
    if (D > 0.0) {
      from_r(D, 0.0);
    } else if (D == 0.0) {
      out.structure = RootStructure::repeated;
      out.z1 = out.z2 = Eigen::Vector4d(-0.5 * p0, 0, 0, 0);
    } else {
      out.structure = RootStructure::sphere;
      const double l = std::sqrt(-D);
      out.z1 = Eigen::Vector4d(-0.5 * p0, l, 0, 0);
      out.z2 = Eigen::Vector4d(-0.5 * p0, -l, 0, 0);
    }
    return out;
  }
  const double a1 = q0 + 0.25 * (a * a - p0 * p0);  // (3.12)
  const double d = c - 0.5 * p0 * a;
  const double a2 = d * d;                         // (3.12)
  const double B = 4.0 * (4.0 * a1 + a * a);        // (3.11)
  const double C = 4.0 * (a1 * a * a - b * b - a2);
  const double D = -a2 * a * a;
  if (!std::isfinite(B) || !std::isfinite(C) || !std::isfinite(D))
    throw std::invalid_argument("gains too large: the coefficients of the cubic (3.11) overflow (a = " +
                                format_number(a) + ", b = " + format_number(b) + ", c = " +
                                format_number(c) + ")");
  if (D < 0.0) {  // (3.14) holds
    from_r(positive_cubic_root(B, C, D), d);
    return out;
  }
  // d a = 0 (to working precision): the u = 0 roots z1 = −a/2 ± δ^{1/2} or the positive root of f/r.
  const double ba = b / a;
  const double delta = a1 - ba * ba;
  if (delta < 0.0) {
    from_r(positive_quadratic_root(B / 4.0, C / 4.0), d);
  } else if (delta > 0.0) {
    const double s = std::sqrt(delta);
    out.z1 = Eigen::Vector4d(-0.5 * p0, -0.5 * a + s, 0, ba);
    out.z2 = Eigen::Vector4d(-0.5 * p0, -0.5 * a - s, 0, ba);
  } else {
    out.structure = RootStructure::repeated;
    out.z1 = out.z2 = Eigen::Vector4d(-0.5 * p0, -0.5 * a, 0, ba);
  }
  return out;
}

}  // namespace

CanonicalFrame canonical_frame(const Eigen::Vector3d& p_v, const Eigen::Vector3d& q_v) {
  require_finite(p_v, "p_v");
  require_finite(q_v, "q_v");
  CanonicalFrame fr;
  const double qn = q_v.stableNorm();
  Eigen::Vector3d e1, e2;
  if (p_v.isZero(0.0)) {
    if (qn == 0.0) return fr;  // real gains: any axes
    e1 = q_v / qn;
    fr.c = qn;
    e2 = any_normal(e1);
  } else {
    fr.a = p_v.stableNorm();
    e1 = p_v / fr.a;
    fr.c = e1.dot(q_v);  // (3.13): (q_v·p_v)/a
    const Eigen::Vector3d w = q_v - fr.c * e1;
    const double wn = w.stableNorm();
    // q_v ∥ p_v to rounding: w is noise and its direction meaningless; any normal gives b = 0.
    if (wn > 16.0 * kEps * qn) {
      e2 = (w - e1.dot(w) * e1).normalized();
      fr.b = e2.dot(q_v);  // (3.13): (|q_v|² − c²)^{1/2}, without the cancellation
    } else {
      e2 = any_normal(e1);
    }
  }
  fr.rotation.row(0) = e1;
  fr.rotation.row(1) = e2;
  fr.rotation.row(2) = e1.cross(e2);
  return fr;
}

const char* to_string(RootStructure s) {
  switch (s) {
    case RootStructure::distinct: return "distinct";
    case RootStructure::repeated: return "repeated";
    case RootStructure::sphere: return "sphere";
  }
  return "unknown";
}

double characteristic_residual(const Eigen::Vector4d& z, const Eigen::Vector4d& p,
                               const Eigen::Vector4d& q) {
  const double scale = z.squaredNorm() + p.norm() * z.norm() + q.norm();
  const double res = (quaternion_product(z, z) + quaternion_product(p, z) + q).norm();
  return scale > 0.0 ? res / scale : res;
}

QuaternionRoots quaternion_roots(const Eigen::Vector4d& p, const Eigen::Vector4d& q) {
  require_finite(p, "p");
  require_finite(q, "q");
  QuaternionRoots out;
  out.frame = canonical_frame(p.tail<3>(), q.tail<3>());
  const FrameRoots fr = frame_roots(p[0], q[0], out.frame);
  // Back to the original axes: z_v = Rᵀ z_v'.
  const auto back = [&](const Eigen::Vector4d& zc) {
    Eigen::Vector4d z;
    z[0] = zc[0];
    z.tail<3>() = out.frame.rotation.transpose() * zc.tail<3>();
    return z;
  };
  out.z1 = back(fr.z1);
  out.z2 = back(fr.z2);
  out.structure = fr.structure;
  out.r = fr.r;
  out.residual = std::max(characteristic_residual(out.z1, p, q), characteristic_residual(out.z2, p, q));
  return out;
}

std::array<std::complex<double>, 8> characteristic_eigenvalues(const QuaternionRoots& roots) {
  std::array<std::complex<double>, 8> ev;
  int k = 0;
  for (const Eigen::Vector4d* z : {&roots.z1, &roots.z2}) {
    const double w = z->tail<3>().norm();
    for (double sign : {1.0, -1.0}) {
      ev[k++] = {(*z)[0], sign * w};
      ev[k++] = {(*z)[0], sign * w};
    }
  }
  return ev;
}

}  // namespace etalon
