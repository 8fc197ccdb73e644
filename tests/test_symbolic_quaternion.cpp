// Quaternion algebra over GiNaC: the identities the laws and proofs rest on, checked symbolically.
#define BOOST_TEST_MODULE symbolic_quaternion
#include <boost/test/unit_test.hpp>

#include "symbolic/error_coordinates.hpp"
#include "symbolic/quaternion.hpp"
#include "symbolic/unit_sphere.hpp"

using namespace etalon::symbolic;
using GiNaC::symbol;

namespace {
Quat quat(const std::string& n) {
  return {symbol(n + "0"), {{symbol(n + "1"), symbol(n + "2"), symbol(n + "3")}}};
}
bool zero(const Quat& q) {
  for (int i = 0; i < 4; ++i)
    if (!GiNaC::expand(q[i]).is_zero()) return false;
  return true;
}
}  // namespace

BOOST_AUTO_TEST_CASE(hamilton_units) {
  const Quat i = Quat::from_vector({{1, 0, 0}}), j = Quat::from_vector({{0, 1, 0}}),
             k = Quat::from_vector({{0, 0, 1}});
  BOOST_TEST(zero(i * j - k));
  BOOST_TEST(zero(j * k - i));
  BOOST_TEST(zero(k * i - j));
  BOOST_TEST(zero(i * i + Quat::from_scalar(1)));
  BOOST_TEST(!zero(i * j - j * i));   // non-commutative
}

BOOST_AUTO_TEST_CASE(associativity_conjugate_and_norm) {
  const Quat a = quat("a"), b = quat("b"), c = quat("c");
  BOOST_TEST(zero((a * b) * c - a * (b * c)));
  BOOST_TEST(zero(conj(a * b) - conj(b) * conj(a)));
  const Quat n = a * conj(a);
  BOOST_TEST(GiNaC::expand(n.w - norm(a)).is_zero());
  BOOST_TEST(zero(Quat::from_vector(n.v)));
  BOOST_TEST(GiNaC::expand(norm(a * b) - norm(a) * norm(b)).is_zero());   // ‖ab‖ = ‖a‖‖b‖
}

BOOST_AUTO_TEST_CASE(rotation_form_equals_products_on_the_sphere) {
  const Quat a = quat("a");
  const Vec3 v{{symbol("v1"), symbol("v2"), symbol("v3")}};
  const Quat products = conj(a) * Quat::from_vector(v) * a;
  const Vec3 r = rotate_by_conjugate(a, v);
  const auto sym0 = GiNaC::ex_to<symbol>(a.w);
  const GiNaC::ex rest = 1 - dot(a.v, a.v);
  for (int i = 0; i < 3; ++i) {
    BOOST_TEST(reduce_modulo(products.v[i] - r[i], sym0, rest).is_zero());
    // ... but not as polynomials: the cross-product form needs ‖a‖ = 1.
    BOOST_TEST(!GiNaC::expand(products.v[i] - r[i]).is_zero());
  }
  BOOST_TEST(reduce_modulo(products.w, sym0, rest).is_zero());
}

BOOST_AUTO_TEST_CASE(reduction_and_rational_sphere_points) {
  const symbol x("x"), y("y");
  const GiNaC::ex rest = 1 - y * y;
  BOOST_TEST(reduce_modulo(GiNaC::pow(x, 3), x, rest).is_equal(GiNaC::expand(x * rest)));
  BOOST_TEST(!reduce_modulo(x + y, x, rest).is_zero());
  RationalSampler r(7);
  for (int k = 0; k < 50; ++k) {
    const auto q = r.unit_quaternion();
    BOOST_TEST((q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).is_equal(1));
  }
}

// The witness's evaluation: the number subs gives, shared subexpressions and negative powers
// included; a symbol without a value or a vanishing denominator is an error, not a number.
BOOST_AUTO_TEST_CASE(exact_value_is_the_value_subs_gives) {
  const symbol x("x"), y("y"), z("z");
  const GiNaC::ex shared = GiNaC::pow(1 + x / y, -2) * (x - z);
  const GiNaC::ex f = shared * shared - 3 * shared / (x * x + z) + GiNaC::pow(y, 5) * shared;
  RationalSampler r(11);
  for (int k = 0; k < 20; ++k) {
    const GiNaC::exmap point{{x, r.uniform(-2, 2)}, {y, r.uniform(-2, 2)}, {z, r.uniform(1, 3)}};
    BOOST_TEST(GiNaC::ex(exact_value(f, point)).is_equal(f.subs(point)));
  }
  BOOST_CHECK_THROW(exact_value(f, {{x, 1}, {y, 2}}), std::logic_error);
  BOOST_CHECK_THROW(exact_value(f, {{x, -2}, {y, 2}, {z, 1}}), GiNaC::pole_error);   // 1 + x/y = 0
}

// vanishes_on over a nested denominator (1 + Θ²)⁻¹, Θ = a_v/a0, equal to a0² on the sphere; and,
// where the common denominator itself vanishes on the sphere, over the full normal form.
BOOST_AUTO_TEST_CASE(vanishing_on_the_sphere_through_nested_denominators) {
  const Quat a = quat("a");
  const std::vector<std::pair<symbol, GiNaC::ex>> sphere{{GiNaC::ex_to<symbol>(a.w), 1 - dot(a.v, a.v)}};
  const Vec3 theta{{a.v[0] / a.w, a.v[1] / a.w, a.v[2] / a.w}};
  const GiNaC::ex inv = 1 / (1 + dot(theta, theta));
  BOOST_TEST(vanishes_on(inv - a.w * a.w, sphere));
  BOOST_TEST(vanishes_on(a.v[0] * inv / a.w - a.w * theta[0] * a.w, sphere));
  BOOST_TEST(!vanishes_on(inv - a.w, sphere));
  BOOST_TEST(!vanishes_on(inv - 1, sphere));
  const symbol x("x"), y("y");
  const GiNaC::ex B = dot(a.v, a.v) + a.w * a.w - 1;   // zero on the sphere
  BOOST_TEST(vanishes_on(GiNaC::expand(B * x) / B - x, sphere));
  BOOST_TEST(!vanishes_on(GiNaC::expand(B * x) / B - y, sphere));
}
