#pragma once
// Roots of the quaternion characteristic equation (3.9) z² + p∘z + q = 0 of (1.7) μ̈ + p∘μ̇ + q∘μ = 0,
// by (3.10)-(3.13) through the positive root r of the cubic (3.11), read in the canonical axes
// where p_v = a i1 and q_v = c i1 + b i2 (b ≥ 0). Quaternions are scalar-first Eigen::Vector4d.
//
// Every left root z gives the solutions μ = e^{zt}∘c (z commutes with e^{zt}), and the eight
// eigenvalues of (1.11) are z_i0 ± i|z_iv|, each twice.
#include <Eigen/Core>

#include <array>
#include <complex>

namespace etalon {

// Axes in which (3.10)-(3.13) read: rows of `rotation` are the new unit axes in the old ones, so a
// vector's new components are rotation · v (a proper rotation: an automorphism of the quaternion
// product, hence (3.9) keeps its form). p_v' = a i1, q_v' = c i1 + b i2 with a ≥ 0, b ≥ 0.
// p_v = 0: q_v is put on i1 (a = 0, c = |q_v|, b = 0); the printed c = (q_v·p_v)/a is undefined.
// q_v ∥ p_v (b = 0): i2 is any axis normal to p_v.
struct CanonicalFrame {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  double a = 0, b = 0, c = 0;
};
CanonicalFrame canonical_frame(const Eigen::Vector3d& p_v, const Eigen::Vector3d& q_v);

enum class RootStructure {
  distinct,  // two roots, z1 ≠ z2: the general solution (3.8) applies
  repeated,  // one root z1 = z2: a(c − p0 a/2) = 0 and the two roots have merged (see .cpp)
  sphere,    // p, q real with p0² < 4 q0: every −p0/2 + l n (n any unit vector) is a root;
             // z1, z2 are the two on n = i1 (they suffice for (3.8))
};
const char* to_string(RootStructure s);

struct QuaternionRoots {
  Eigen::Vector4d z1;  // (3.10) with the + sign: the root with the larger scalar part
  Eigen::Vector4d z2;  // (3.10) with the − sign
  RootStructure structure = RootStructure::distinct;
  // The positive root of (3.11) (of f(r)/r when a(c − p0 a/2) = 0), so that z_i0 = ±r^{1/2} − p0/2;
  // 0 when the roots share their scalar part (no positive root exists then).
  double r = 0;
  CanonicalFrame frame;
  // max over both roots of |z² + p∘z + q| / (|z|² + |p||z| + |q|): the relative residual of (3.9).
  double residual = 0;
};

// p, q finite (std::invalid_argument naming the bad one otherwise). Any finite gains have roots; a
// pair with z_i0 ≥ 0 is an unstable answer, not an error.
QuaternionRoots quaternion_roots(const Eigen::Vector4d& p, const Eigen::Vector4d& q);

// |z² + p∘z + q| / (|z|² + |p||z| + |q|), the residual used above.
double characteristic_residual(const Eigen::Vector4d& z, const Eigen::Vector4d& p,
                               const Eigen::Vector4d& q);

// The eight eigenvalues of (1.11) from the roots: z10 ± i|z1v|, z20 ± i|z2v|, each twice, in the
// order z1+, z1+, z1−, z1−, z2+, z2+, z2−, z2−.
std::array<std::complex<double>, 8> characteristic_eigenvalues(const QuaternionRoots& roots);

}  // namespace etalon
