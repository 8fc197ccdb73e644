// The committed generated kernels against an independent evaluation: the control derived from the
// reference form by GiNaC (derivation.hpp, not the printed steps the generator emits), evaluated in
// floating point, at 1000 random states per law; torque from (2.9) written with Eigen; and the error
// kernel against the form's variable and its time derivative taken by GiNaC along the closed loop.
// The measure is max over components of |generated − reference| / max |reference| per output vector.
#define BOOST_TEST_MODULE generated_kernels
#include <boost/test/unit_test.hpp>

#include "etalon/generated/catalogue.hpp"
#include "symbolic/derivation.hpp"

#include <Eigen/Dense>

#include <iterator>
#include <random>

using namespace etalon::symbolic;
namespace gen = etalon::generated;

namespace {

struct Worst {
  double law = 0, error = 0;
};

Worst max_relative_difference(const gen::LawEntry& entry, int states) {
  const Law& law = find_law(entry.id);
  ControlledBody b(law.shape());
  const ReferenceForm form = law.reference_form();
  const DerivedControl d = derive_control(b, form);
  // The form's variable and its rate along the closed loop with the derived state rates.
  const std::vector<ex> x = form.homogeneous_variable(b);
  std::vector<ex> rates;
  for (const ex& r : d.state_rates) rates.push_back(d.in_body(r));
  const VectorField field = closed_loop_field(b, Vec3{}, rates);
  std::vector<ex> x_dot;
  for (const ex& xi : x) x_dot.push_back(time_derivative(xi, field));

  std::mt19937 rng(4242);
  std::uniform_real_distribution<double> u(-1, 1);
  Worst worst;
  auto rel = [](const Eigen::VectorXd& a, const Eigen::VectorXd& r) {
    return (a - r).lpNorm<Eigen::Infinity>() / std::max(r.lpNorm<Eigen::Infinity>(), 1e-300);
  };
  for (int k = 0; k < states; ++k) {
    Eigen::Vector4d lam = Eigen::Vector4d::NullaryExpr([&](Eigen::Index) { return u(rng); }).normalized();
    Eigen::Vector4d lamp = Eigen::Vector4d::NullaryExpr([&](Eigen::Index) { return u(rng); }).normalized();
    // Away from ν0 = 0, where the laws in ν_v or Θ are singular by construction.
    if (std::abs(lam.dot(lamp)) < 0.2) { --k; continue; }
    Eigen::Vector3d w = 2 * Eigen::Vector3d::NullaryExpr([&](Eigen::Index) { return u(rng); });
    Eigen::Vector3d wz = Eigen::Vector3d::NullaryExpr([&](Eigen::Index) { return u(rng); });
    Eigen::Vector3d ez = Eigen::Vector3d::NullaryExpr([&](Eigen::Index) { return u(rng); });
    Eigen::Vector3d M = Eigen::Vector3d::NullaryExpr([&](Eigen::Index) { return u(rng); });
    double st[2] = {0.5 + std::abs(u(rng)) * 2, u(rng)};
    double g[gen::max_gains];
    for (int i = 0; i < entry.gain_count; ++i) g[i] = 0.2 + std::abs(u(rng)) * 2;
    Eigen::Matrix3d A = Eigen::Matrix3d::NullaryExpr([&](Eigen::Index, Eigen::Index) { return u(rng); });
    const Eigen::Matrix3d J = A * A.transpose() + 3 * Eigen::Matrix3d::Identity();

    gen::LawInputs in{};
    for (int i = 0; i < 4; ++i) in.lambda[i] = lam[i], in.lambda_p[i] = lamp[i];
    for (int i = 0; i < 3; ++i) in.omega_x[i] = w[i], in.omega_z[i] = wz[i], in.eps_z[i] = ez[i], in.M[i] = M[i];
    const double Jp[6] = {J(0, 0), J(1, 1), J(2, 2), J(0, 1), J(0, 2), J(1, 2)};
    for (int i = 0; i < 6; ++i) in.J[i] = Jp[i];
    gen::LawOutputs out{};
    entry.kernel(in, g, st, &out);
    gen::ErrorOutputs err{};
    entry.error_kernel(in, g, st, &err);

    GiNaC::exmap m;
    for (int i = 0; i < 4; ++i) m[b.lambda[i]] = lam[i], m[b.lambda_p[i]] = lamp[i];
    for (int i = 0; i < 3; ++i)
      m[b.omega_x[i]] = w[i], m[b.omega_z[i]] = wz[i], m[b.eps_z[i]] = ez[i], m[b.M[i]] = M[i];
    const auto gains = b.gain_symbols();
    for (std::size_t i = 0; i < gains.size(); ++i) m[gains[i]] = g[i];
    const auto states_sym = b.state_symbols();
    for (std::size_t i = 0; i < states_sym.size(); ++i) m[states_sym[i]] = st[i];
    // The error coordinates n, d at this state, from their body-coordinate definitions, so the
    // derived expressions (in error coordinates) are evaluated without expanding them in λ, λ°.
    GiNaC::exmap me = m;
    for (const auto& [sym, def] : d.to_body) me[sym] = GiNaC::evalf(def.subs(m));
    auto value = [&](const GiNaC::ex& e) {
      return GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e.subs(me))).to_double();
    };
    auto body_value = [&](const GiNaC::ex& e) {
      return GiNaC::ex_to<GiNaC::numeric>(GiNaC::evalf(e.subs(m))).to_double();
    };
    Eigen::Vector3d eps_ref(value(d.eps_x[0]), value(d.eps_x[1]), value(d.eps_x[2]));
    const Eigen::Vector3d torque_ref = J * eps_ref + w.cross(J * w) - M;   // (2.9)
    Eigen::VectorXd rate_ref(d.state_rates.size()), rate(d.state_rates.size());
    for (std::size_t i = 0; i < d.state_rates.size(); ++i)
      rate_ref[i] = value(d.state_rates[i]), rate[i] = out.state_rate[i];
    Eigen::VectorXd x_ref(x.size()), xd_ref(x.size()), xg(x.size()), xdg(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
      x_ref[i] = body_value(x[i]), xd_ref[i] = body_value(x_dot[i]);
      xg[i] = err.x[i], xdg[i] = err.x_dot[i];
    }
    worst.law = std::max({worst.law, rel(Eigen::Map<Eigen::Vector3d>(out.eps_x), eps_ref),
                          rel(Eigen::Map<Eigen::Vector3d>(out.torque), torque_ref),
                          rate.size() ? rel(rate, rate_ref) : 0.0});
    worst.error = std::max({worst.error, rel(xg, x_ref), rel(xdg, xd_ref)});
  }
  return worst;
}

}  // namespace

// Every kernel of the generated catalogue — a new law is covered without a new test here.
BOOST_AUTO_TEST_CASE(every_kernel_matches_the_derivation) {
  BOOST_TEST(std::size(gen::catalogue) == law_catalogue().size());
  for (const auto& entry : gen::catalogue) {
    BOOST_TEST_CONTEXT(entry.equations) {
      const Law& law = find_law(entry.id);
      BOOST_TEST(law.reference_form().number() == entry.reference_form);
      BOOST_TEST(gain_inputs(law.shape().gains).size() == entry.gain_count);
      BOOST_TEST(error_dimension(law.shape().variable) == entry.error_dimension);
      const Worst worst = max_relative_difference(entry, 1000);
      BOOST_TEST_MESSAGE(entry.equations << ": max relative difference " << worst.law
                                         << " (law), " << worst.error << " (error variable) over 1000 states");
      BOOST_TEST(worst.law <= 1e-12);
      BOOST_TEST(worst.error <= 1e-12);
    }
  }
}
