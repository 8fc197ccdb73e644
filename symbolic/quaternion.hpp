#pragma once
// Quaternion and 3-vector algebra over GiNaC expressions (docs/math.md §1).
// Scalar first, Hamilton product: a∘b = a0 b0 − a_v·b_v + a0 b_v + b0 a_v + a_v × b_v.
#include <ginac/ginac.h>

#include <array>

namespace etalon::symbolic {

using GiNaC::ex;

struct Vec3 {
  std::array<ex, 3> c{0, 0, 0};
  const ex& operator[](int i) const { return c[i]; }
  ex& operator[](int i) { return c[i]; }
};

struct Quat {
  ex w = 0;   // scalar part
  Vec3 v;     // vector part
  static Quat from_vector(const Vec3& v) { return Quat{0, v}; }
  static Quat from_scalar(const ex& w) { return Quat{w, Vec3{}}; }
  const ex& operator[](int i) const { return i == 0 ? w : v[i - 1]; }
  ex& operator[](int i) { return i == 0 ? w : v[i - 1]; }
};

Vec3 operator+(const Vec3& a, const Vec3& b);
Vec3 operator-(const Vec3& a, const Vec3& b);
Vec3 operator-(const Vec3& a);
Vec3 operator*(const ex& k, const Vec3& a);
ex dot(const Vec3& a, const Vec3& b);
Vec3 cross(const Vec3& a, const Vec3& b);

Quat operator+(const Quat& a, const Quat& b);
Quat operator-(const Quat& a, const Quat& b);
Quat operator*(const ex& k, const Quat& a);
Quat operator*(const Quat& a, const Quat& b);   // Hamilton product a∘b
Quat conj(const Quat& a);                        // ā = a0 − a_v
ex norm(const Quat& a);                          // ‖a‖ = a∘ā (the paper's "норма")

// ā∘v∘a for a unit quaternion a, in the cross-product form v + a0 t − a_v × t, t = 2 v × a_v.
// Equal to the two Hamilton products only where ‖a‖ = 1; the proofs reduce modulo that constraint.
Vec3 rotate_by_conjugate(const Quat& a, const Vec3& v);

// [diag(d) + sign·K(v)] x = d∘x + sign·v × x: the matrix gains P0 + K(p_v) of (1.1) (sign +1) and
// P0* − K(p_v*) of (1.2) (sign −1).
Vec3 matrix_gain_times(const Vec3& diagonal, const Vec3& skew, int sign, const Vec3& x);

// y = J x for the symmetric inertia tensor J = [[J11 J12 J13] [J12 J22 J23] [J13 J23 J33]],
// packed as J11 J22 J33 J12 J13 J23.
Vec3 symmetric_times(const std::array<ex, 6>& J, const Vec3& x);

}  // namespace etalon::symbolic
