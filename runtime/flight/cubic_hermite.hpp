#pragma once
// The cubic Hermite interpolant on [t_a, t_b] of values x_a, x_b and derivatives v_a, v_b, and its
// first two derivatives. The program motions use it for ω_Z° between stream samples and for the
// minimum-acceleration solution of the two-point problems of (4.4), (4.5): among all curves meeting
// x and ẋ at both ends it is the one that minimizes ∫ |ẍ|² dt (each component is a cubic).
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

}  // namespace etalon
