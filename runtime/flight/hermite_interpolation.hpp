#pragma once
// Hermite interpolants on [t_a, t_b] and their first two derivatives:
// - cubic, of values x and derivatives v at both ends: ω_Z° between stream samples; among all
//   curves meeting x, ẋ at both ends it minimizes ∫ |ẍ|² dt;
// - quintic, of x, v and second derivatives a at both ends: the two-point problems of (4.4), (4.5);
//   among all curves meeting x, ẋ, ẍ at both ends it minimizes ∫ |d³x/dt³|² dt.
#include <Eigen/Core>

namespace etalon {

template <class Vector>
struct HermiteValue {
  Vector x, x_dot, x_ddot;
};

template <class Vector>
HermiteValue<Vector> cubic_hermite(double t_a, const Vector& x_a, const Vector& v_a, double t_b,
                                   const Vector& x_b, const Vector& v_b, double t) {
  const double h = t_b - t_a;
  const double s = (t - t_a) / h;
  const double s2 = s * s, s3 = s2 * s;
  const Vector x = (2 * s3 - 3 * s2 + 1) * x_a + (s3 - 2 * s2 + s) * h * v_a +
                   (-2 * s3 + 3 * s2) * x_b + (s3 - s2) * h * v_b;
  const Vector x_dot = ((6 * s2 - 6 * s) / h) * x_a + (3 * s2 - 4 * s + 1) * v_a +
                       ((-6 * s2 + 6 * s) / h) * x_b + (3 * s2 - 2 * s) * v_b;
  const Vector x_ddot = ((12 * s - 6) / (h * h)) * x_a + ((6 * s - 4) / h) * v_a +
                        ((-12 * s + 6) / (h * h)) * x_b + ((6 * s - 2) / h) * v_b;
  return {x, x_dot, x_ddot};
}

template <class Vector>
HermiteValue<Vector> quintic_hermite(double t_a, const Vector& x_a, const Vector& v_a,
                                     const Vector& a_a, double t_b, const Vector& x_b,
                                     const Vector& v_b, const Vector& a_b, double t) {
  const double h = t_b - t_a;
  const double s = (t - t_a) / h;
  const double s2 = s * s, s3 = s2 * s, s4 = s3 * s, s5 = s4 * s;
  const Vector va = h * v_a, vb = h * v_b, aa = h * h * a_a, ab = h * h * a_b;
  const Vector x = (1 - 10 * s3 + 15 * s4 - 6 * s5) * x_a + (s - 6 * s3 + 8 * s4 - 3 * s5) * va +
                   (0.5 * s2 - 1.5 * s3 + 1.5 * s4 - 0.5 * s5) * aa +
                   (0.5 * s3 - s4 + 0.5 * s5) * ab + (-4 * s3 + 7 * s4 - 3 * s5) * vb +
                   (10 * s3 - 15 * s4 + 6 * s5) * x_b;
  const Vector d = (-30 * s2 + 60 * s3 - 30 * s4) * x_a + (1 - 18 * s2 + 32 * s3 - 15 * s4) * va +
                   (s - 4.5 * s2 + 6 * s3 - 2.5 * s4) * aa + (1.5 * s2 - 4 * s3 + 2.5 * s4) * ab +
                   (-12 * s2 + 28 * s3 - 15 * s4) * vb + (30 * s2 - 60 * s3 + 30 * s4) * x_b;
  const Vector dd = (-60 * s + 180 * s2 - 120 * s3) * x_a + (-36 * s + 96 * s2 - 60 * s3) * va +
                    (1 - 9 * s + 18 * s2 - 10 * s3) * aa + (3 * s - 12 * s2 + 10 * s3) * ab +
                    (-24 * s + 84 * s2 - 60 * s3) * vb + (60 * s - 180 * s2 + 120 * s3) * x_b;
  return {x, d / h, dd / (h * h)};
}

}  // namespace etalon
