// The formal checks of sec. 4 (symbolic/program_equations.hpp): the printed formulas agree, and each
// check rejects deliberately wrong inputs (a flipped sign, a dropped factor 2, a swapped product).
#define BOOST_TEST_MODULE symbolic_program_equations
#include <boost/test/unit_test.hpp>

#include "symbolic/program_equations.hpp"

using namespace etalon::symbolic;
using GiNaC::ex;

BOOST_AUTO_TEST_CASE(every_printed_program_formula_agrees) {
  const auto rows = check_program_equations();
  BOOST_TEST(rows.size() == 7u);
  for (const auto& r : rows) {
    BOOST_TEST_MESSAGE(r.equation << ": " << r.status << " — " << r.checked);
    BOOST_TEST(r.agrees(), r.equation << " " << r.checked << ": " << r.difference);
    BOOST_TEST(r.difference == "0");
    BOOST_TEST(!r.part.empty());
  }
  BOOST_TEST(rows.front().reading.find("overdot lost") != std::string::npos);  // ϑ̇ = c r⁻²
}

BOOST_AUTO_TEST_CASE(gibbs_reference_mutants_are_rejected) {
  // The sign of Θ × u°.
  const auto flipped = check_gibbs_reference_program([](const Vec3& th, const Vec3& w, const Vec3& u, const ex& p, const ex& q) {
    const ex n = 1 + dot(th, th);
    return (-2 * q / n) * th - (p + dot(th, w)) * w + (2 / n) * (u + cross(th, u));
  });
  BOOST_TEST(flipped.status == "differs");
  BOOST_TEST(flipped.difference != "0");
  // The factor 2 of 2(1 + Θ²)⁻¹(u° − Θ × u°).
  const auto halved = check_gibbs_reference_program([](const Vec3& th, const Vec3& w, const Vec3& u, const ex& p, const ex& q) {
    const ex n = 1 + dot(th, th);
    return (-2 * q / n) * th - (p + dot(th, w)) * w + (1 / n) * (u - cross(th, u));
  });
  BOOST_TEST(halved.status == "differs");
  // The term Θ·ω_Z° dropped.
  const auto dropped = check_gibbs_reference_program([](const Vec3& th, const Vec3& w, const Vec3& u, const ex& p, const ex& q) {
    const ex n = 1 + dot(th, th);
    return (-2 * q / n) * th - p * w + (2 / n) * (u - cross(th, u));
  });
  BOOST_TEST(dropped.status == "differs");
}

BOOST_AUTO_TEST_CASE(quaternion_reference_mutants_are_rejected) {
  const Quat one = Quat::from_scalar(1);
  auto inv = [](const Quat& a) { return (1 / norm(a)) * conj(a); };
  const ex half = GiNaC::numeric(1, 2);
  // The factor 2 of 2N⁻¹∘U°.
  const auto halved = check_quaternion_reference_program([&](const Quat& N, const Quat& Om, const Quat& U, const Quat& p, const Quat& q) {
    return ex(-2) * ((one - inv(N)) * q) - Om * p - half * (Om * Om) + inv(N) * U;
  });
  BOOST_TEST(halved.status == "differs");
  // The sign of Ω_Z°∘p°.
  const auto flipped = check_quaternion_reference_program([&](const Quat& N, const Quat& Om, const Quat& U, const Quat& p, const Quat& q) {
    return ex(-2) * ((one - inv(N)) * q) + Om * p - half * (Om * Om) + ex(2) * (inv(N) * U);
  });
  BOOST_TEST(flipped.status == "differs");
  // The product order U°∘N⁻¹.
  const auto swapped = check_quaternion_reference_program([&](const Quat& N, const Quat& Om, const Quat& U, const Quat& p, const Quat& q) {
    return ex(-2) * ((one - inv(N)) * q) - Om * p - half * (Om * Om) + ex(2) * (U * inv(N));
  });
  BOOST_TEST(swapped.status == "differs");
}

BOOST_AUTO_TEST_CASE(orbital_mutants_are_rejected) {
  // The factor 2 dropped, and the reading with the anomaly rate as an extra factor.
  const auto halved = check_orbital_program([](const ex& c, const ex& e, const ex& p, const ex& r, const ex& s, const ex&) {
    return -(e * c * c / p) * GiNaC::pow(r, -3) * s;
  });
  BOOST_TEST(halved.at(0).status == "agrees");  // the kinematics row does not use it
  BOOST_TEST(halved.at(1).status == "differs");
  const auto extra_rate = check_orbital_program([](const ex& c, const ex& e, const ex& p, const ex& r, const ex& s, const ex& th_dot) {
    return -2 * (e * c * c / p) * GiNaC::pow(r, -3) * s * th_dot;
  });
  BOOST_TEST(extra_rate.at(1).status == "differs");
}

BOOST_AUTO_TEST_CASE(euler_rotation_mutants_are_rejected) {
  EulerRotationReading plus_sign;
  plus_sign.initial_sign = +1;  // (4.3) with + e_Z sin(φ*/2)
  const auto a = check_euler_rotation(plus_sign);
  BOOST_TEST(a.at(0).status == "agrees");  // (4.2) itself holds for any λ°(t0)
  BOOST_TEST(a.at(2).status == "differs");
  EulerRotationReading conjugate;
  conjugate.xi_by_conjugate = true;  // e_ξ = λ̄*°∘e_Z∘λ*°: the conversion the other way round
  const auto b = check_euler_rotation(conjugate);
  BOOST_TEST(b.at(1).status == "differs");
  BOOST_TEST(b.at(2).status == "agrees");
}
