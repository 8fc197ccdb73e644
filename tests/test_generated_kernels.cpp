// The committed generated kernels against an independent evaluation: the control derived from the
// reference form by GiNaC (derivation.hpp, not the printed steps the generator emits), evaluated in
// floating point, at 1000 random states per law; torque from (2.9) written with Eigen. The measure is
// max over components of |generated − reference| / max |reference| for each output vector.
#define BOOST_TEST_MODULE generated_kernels
#include <boost/test/unit_test.hpp>

#include "generated/catalogue.hpp"
#include "symbolic/derivation.hpp"

#include <Eigen/Dense>

#include <iterator>
#include <random>

using namespace etalon::symbolic;

namespace {

double max_relative_difference(const std::string& law_id, etalon::generated::LawKernel kernel,
                               int states) {
  const Law& law = find_law(law_id);
  ControlledBody b;
  const DerivedControl d = derive_control(b, law.reference_form(), law.p(b), law.q(b));
  std::mt19937 rng(4242);
  std::uniform_real_distribution<double> u(-1, 1);
  double worst = 0;
  for (int k = 0; k < states; ++k) {
    Eigen::Vector4d lam = Eigen::Vector4d::NullaryExpr([&](Eigen::Index) { return u(rng); }).normalized();
    Eigen::Vector4d lamp = Eigen::Vector4d::NullaryExpr([&](Eigen::Index) { return u(rng); }).normalized();
    Eigen::Vector3d w = 2 * Eigen::Vector3d::NullaryExpr([&](Eigen::Index) { return u(rng); });
    Eigen::Vector3d wz = Eigen::Vector3d::NullaryExpr([&](Eigen::Index) { return u(rng); });
    Eigen::Vector3d ez = Eigen::Vector3d::NullaryExpr([&](Eigen::Index) { return u(rng); });
    Eigen::Vector3d M = Eigen::Vector3d::NullaryExpr([&](Eigen::Index) { return u(rng); });
    const double s = 0.5 + std::abs(u(rng)) * 2, om0 = u(rng), p0 = 1 + std::abs(u(rng)),
                 q0 = 0.2 + std::abs(u(rng));
    Eigen::Matrix3d A = Eigen::Matrix3d::NullaryExpr([&](Eigen::Index, Eigen::Index) { return u(rng); });
    const Eigen::Matrix3d J = A * A.transpose() + 3 * Eigen::Matrix3d::Identity();
    const double Jp[6] = {J(0, 0), J(1, 1), J(2, 2), J(0, 1), J(0, 2), J(1, 2)};

    double eps[3], torque[3], aux[2];
    kernel(lam.data(), w.data(), lamp.data(), wz.data(), ez.data(), s, om0, p0, q0, Jp, M.data(),
           eps, torque, aux);

    GiNaC::exmap m;
    for (int i = 0; i < 4; ++i) m[b.lambda[i]] = lam[i], m[b.lambda_p[i]] = lamp[i];
    for (int i = 0; i < 3; ++i)
      m[b.omega_x[i]] = w[i], m[b.omega_z[i]] = wz[i], m[b.eps_z[i]] = ez[i], m[b.M[i]] = M[i];
    m[b.s] = s, m[b.omega0] = om0, m[b.p0] = p0, m[b.q0] = q0;
    auto value = [&](const GiNaC::ex& e) {
      return GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e.subs(m))).to_double();
    };
    Eigen::Vector3d eps_ref(value(d.eps_x[0]), value(d.eps_x[1]), value(d.eps_x[2]));
    const Eigen::Vector3d torque_ref = J * eps_ref + w.cross(J * w) - M;   // (2.9)
    const Eigen::Vector2d aux_ref(value(d.s_dot), value(d.omega0_dot));

    auto rel = [](const Eigen::VectorXd& a, const Eigen::VectorXd& r) {
      return (a - r).lpNorm<Eigen::Infinity>() / std::max(r.lpNorm<Eigen::Infinity>(), 1e-300);
    };
    worst = std::max({worst, rel(Eigen::Map<Eigen::Vector3d>(eps), eps_ref),
                      rel(Eigen::Map<Eigen::Vector3d>(torque), torque_ref),
                      rel(Eigen::Map<Eigen::Vector2d>(aux), aux_ref)});
  }
  return worst;
}

}  // namespace

// Every kernel of the generated catalogue — a new law is covered without a new test here.
BOOST_AUTO_TEST_CASE(every_kernel_matches_the_derivation) {
  BOOST_TEST(std::size(etalon::generated::catalogue) == law_catalogue().size());
  for (const auto& entry : etalon::generated::catalogue) {
    BOOST_TEST_CONTEXT(entry.equations) {
      BOOST_TEST(find_law(entry.id).reference_form().number() == entry.reference_form);
      const double worst = max_relative_difference(entry.id, entry.kernel, 1000);
      BOOST_TEST_MESSAGE(entry.equations << ": max relative difference " << worst << " over 1000 states");
      BOOST_TEST(worst <= 1e-12);
    }
  }
}
