#include "symbolic/quaternion.hpp"

#include "symbolic/helper_faults.hpp"

namespace etalon::symbolic {

Vec3 operator+(const Vec3& a, const Vec3& b) { return {{a[0] + b[0], a[1] + b[1], a[2] + b[2]}}; }
Vec3 operator-(const Vec3& a, const Vec3& b) { return {{a[0] - b[0], a[1] - b[1], a[2] - b[2]}}; }
Vec3 operator-(const Vec3& a) { return {{-a[0], -a[1], -a[2]}}; }
Vec3 operator*(const ex& k, const Vec3& a) { return {{k * a[0], k * a[1], k * a[2]}}; }
ex dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  if (const HelperFaults* f = helper_faults(); f && f->cross) return f->cross(a, b);
  return {{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}};
}

Quat operator+(const Quat& a, const Quat& b) { return {a.w + b.w, a.v + b.v}; }
Quat operator-(const Quat& a, const Quat& b) { return {a.w - b.w, a.v - b.v}; }
Quat operator*(const ex& k, const Quat& a) { return {k * a.w, k * a.v}; }
Quat operator*(const Quat& a, const Quat& b) {
  return {a.w * b.w - dot(a.v, b.v), a.w * b.v + b.w * a.v + cross(a.v, b.v)};
}
Quat conj(const Quat& a) { return {a.w, -a.v}; }
ex norm(const Quat& a) { return a.w * a.w + dot(a.v, a.v); }

Vec3 rotate_by_conjugate(const Quat& a, const Vec3& v) {
  const Vec3 t = cross(v, ex(2) * a.v);
  return v + a.w * t - cross(a.v, t);
}

Vec3 matrix_gain_times(const Vec3& d, const Vec3& v, int sign, const Vec3& x) {
  if (const HelperFaults* f = helper_faults(); f && f->matrix_gain_times)
    return f->matrix_gain_times(d, v, sign, x);
  return Vec3{{d[0] * x[0], d[1] * x[1], d[2] * x[2]}} + ex(sign) * cross(v, x);
}

Vec3 symmetric_times(const std::array<ex, 6>& J, const Vec3& x) {
  return {{J[0] * x[0] + J[3] * x[1] + J[4] * x[2],
           J[3] * x[0] + J[1] * x[1] + J[5] * x[2],
           J[4] * x[0] + J[5] * x[1] + J[2] * x[2]}};
}

}  // namespace etalon::symbolic
