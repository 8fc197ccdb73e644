#define BOOST_TEST_MODULE runtime_onboard_fuzz
// Random inputs over wide magnitudes (1e-300 … 1e300, zeros, signs, non-unit quaternions within
// and beyond the tolerance, non-physical states) through the law front end (Law::evaluate) and
// OnboardController::update, for every law of the catalogue: no torque that is not finite is ever
// returned (it is an exception instead), and an update that throws leaves the controller exactly as
// it was (its observables bit for bit, and the next update equal to that of a copy taken before).
#include "etalon/runtime/flight/controller_divergence.hpp"
#include "etalon/runtime/flight/onboard_controller.hpp"
#include "etalon/runtime/flight/quaternion.hpp"
#include "tests/test_runtime_scenario.hpp"
#include "tests/test_runtime_support.hpp"

#include <cmath>
#include <random>
#include <string>
#include <typeinfo>
#include <vector>

using namespace etalon;

namespace {

struct Fuzz {
  std::mt19937_64 rng{20021002};
  std::uniform_real_distribution<double> u{0.0, 1.0};

  bool chance(double p) { return u(rng) < p; }
  // A magnitude: 0, or 10^x with x uniform over [lo, hi], either sign.
  double magnitude(double lo, double hi) {
    if (chance(0.03)) return 0.0;
    const double m = std::pow(10.0, lo + (hi - lo) * u(rng));
    return chance(0.5) ? m : -m;
  }
  Eigen::Vector3d direction() {
    std::normal_distribution<double> n;
    Eigen::Vector3d v(n(rng), n(rng), n(rng));
    return v / v.norm();
  }
  Eigen::Vector3d vector(double lo, double hi) {
    if (chance(0.05)) return Eigen::Vector3d::Zero();
    if (chance(0.2)) return {magnitude(lo, hi), magnitude(lo, hi), magnitude(lo, hi)};  // mixed scales
    return std::abs(magnitude(lo, hi)) * direction();
  }
  Eigen::Quaterniond unit() {
    std::normal_distribution<double> n;
    Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
    return q.normalized();
  }
  // Unit, slightly off within the tolerance, beyond it, or wild.
  Eigen::Quaterniond attitude() {
    Eigen::Quaterniond q = unit();
    const double r = u(rng);
    if (r < 0.6) return q;
    if (r < 0.8) q.coeffs() *= 1 + (2 * u(rng) - 1) * unit_quaternion_tolerance;
    else if (r < 0.95) q.coeffs() *= 1 + magnitude(-8.9, 0);
    else q.coeffs() *= magnitude(-300, 300);
    return q;
  }
};

bool same(const OnboardController& a, const OnboardController& b) {
  return (a.lambda().coeffs().array() == b.lambda().coeffs().array()).all() &&
         (a.states().array() == b.states().array()).all() &&
         (a.previous_rate().array() == b.previous_rate().array()).all() &&
         a.hemisphere_pending() == b.hemisphere_pending();
}

}  // namespace

BOOST_AUTO_TEST_CASE(the_law_front_end_never_returns_a_non_finite_torque) {
  Fuzz f;
  const std::vector<Law> laws = test::every_law();
  const std::vector<InertiaTensor> inertias{InertiaTensor(test::scenario_inertia()),
                                            InertiaTensor(Eigen::Vector3d(1e-6, 1, 1).asDiagonal().toDenseMatrix()),
                                            InertiaTensor(Eigen::Vector3d(1e90, 1e90, 1.5e90).asDiagonal().toDenseMatrix())};
  long accepted = 0, refused = 0, non_finite = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const Law& law = laws[i % laws.size()];
    const bool nominal = f.chance(0.5);
    const double lo = nominal ? -3 : -300, hi = nominal ? 1 : 300;
    const ScalarGains g(std::abs(f.magnitude(-3, 3)) + 1e-3, std::abs(f.magnitude(-3, 3)) + 1e-3);
    const LawGains gains = test::gains_for(law, g);
    const ProgramSample p{f.attitude(), f.vector(lo, hi), f.vector(lo, hi)};
    const LawStates states(nominal ? 0.5 + f.u(f.rng) : f.magnitude(-300, 300), f.magnitude(lo, hi));
    try {
      const LawOutput out = law.evaluate(f.attitude(), f.vector(lo, hi), p, states, gains,
                                         inertias[i % inertias.size()], f.vector(lo, hi));
      if (!(out.torque.allFinite() && out.eps_x.allFinite() && out.state_rate.allFinite()))
        BOOST_ERROR("non-finite output returned by " << law.id() << " at iteration " << i);
      ++accepted;
    } catch (const std::invalid_argument&) {  // the inputs' checks
      ++refused;
    } catch (const std::runtime_error&) {  // a non-finite output, reported instead of returned
      ++refused;
      ++non_finite;
    }
  }
  BOOST_TEST_MESSAGE("law front end: " << n << " random inputs, " << accepted << " evaluated, "
                                       << refused << " refused (" << non_finite
                                       << " of them non-finite outputs)");
  BOOST_TEST(accepted > n / 10);  // the inputs reach the kernels, not only the checks
  BOOST_TEST(refused > n / 10);
}

BOOST_AUTO_TEST_CASE(update_never_returns_a_non_finite_torque_and_a_rejected_update_changes_nothing) {
  Fuzz f;
  const InertiaTensor J(test::scenario_inertia());
  std::vector<OnboardController> controllers;
  for (const Law& law : test::every_law())
    controllers.emplace_back(law, test::gains_for(law, ScalarGains(1.0, 0.25)), J, f.unit());
  std::vector<ProgramSample> program(controllers.size(),
                                     ProgramSample{f.unit(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()});
  long accepted = 0, caller = 0, divergence = 0, other = 0, copies_checked = 0, copies_refused = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const std::size_t k = static_cast<std::size_t>(i) % controllers.size();
    OnboardController& c = controllers[k];
    const bool nominal = f.chance(0.7);
    // Nominal: rates up to ~10 rad/s, dt up to 0.3 s (some above the bound), the program moving
    // continuously; wild: anything.
    const double dt = nominal ? std::pow(10.0, -4 + 3.5 * f.u(f.rng)) : f.magnitude(-300, 300);
    const Eigen::Vector3d omega = nominal ? f.vector(-3, 1) : f.vector(-300, 300);
    ProgramSample p = program[k];
    if (nominal) {
      const Eigen::Vector3d wz = f.vector(-3, 0);
      p = {(p.lambda * rotation_increment(wz, 0.01)).normalized(), wz, f.vector(-3, 0)};
    } else {
      p = {f.attitude(), f.vector(-300, 300), f.vector(-300, 300)};
    }
    const Eigen::Vector3d M = nominal ? f.vector(-3, 1) : f.vector(-300, 300);
    const OnboardController before = c;
    try {
      const Eigen::Vector3d U = c.update(dt, omega, p, M);
      if (!U.allFinite()) BOOST_ERROR("non-finite torque returned at iteration " << i);
      if (!(c.states().allFinite() && c.lambda().coeffs().allFinite() &&
            std::abs(c.lambda().norm() - 1) < 1e-12 &&
            (c.law().state_count() == 0 || c.s() > 0)))
        BOOST_ERROR("update left a state that is not one at iteration " << i);
      program[k] = p;
      ++accepted;
    } catch (const std::exception& e) {
      if (dynamic_cast<const std::invalid_argument*>(&e)) ++caller;
      else if (dynamic_cast<const ControllerDivergence*>(&e)) ++divergence;
      else ++other;
      if (!same(c, before)) BOOST_ERROR("a rejected update changed the controller at iteration " << i << ": " << e.what());
      // Now and then, the hidden part too: the next update equals that of the copy.
      if (i % 97 == 0) {
        OnboardController copy = before;
        const ProgramSample next{program[k].lambda, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
        const Eigen::Vector3d w = 1e-3 * f.direction();
        // Both are updated, whatever either does, and must do the same: equal torques, or the
        // same refusal (type and message), and equal observables afterwards.
        struct Outcome {
          std::string refusal;  // empty: accepted
          Eigen::Vector3d torque = Eigen::Vector3d::Zero();
        };
        const auto run = [&](OnboardController& x) {
          Outcome o;
          try {
            o.torque = x.update(1e-3, w, next, Eigen::Vector3d::Zero());
          } catch (const std::exception& r) {
            o.refusal = std::string(typeid(r).name()) + ": " + r.what();
          }
          return o;
        };
        const Outcome a = run(c), b = run(copy);
        if (!(a.refusal == b.refusal && (a.torque.array() == b.torque.array()).all() && same(c, copy)))
          BOOST_ERROR("after a rejected update the controller differs from its copy at iteration "
                      << i << " (\"" << a.refusal << "\" vs \"" << b.refusal << "\")");
        ++copies_checked;
        if (!a.refusal.empty()) ++copies_refused;
      }
      // A controller that diverged, or drifted far, is reset, as flight software would.
      if (dynamic_cast<const ControllerDivergence*>(&e) || f.chance(0.01)) c.reset(f.unit(), f.vector(-3, 0));
    }
  }
  BOOST_TEST_MESSAGE("update: " << n << " random inputs, " << accepted << " accepted, " << caller
                                << " caller errors, " << divergence << " divergences, " << other
                                << " other runtime errors; " << copies_checked << " copies compared (" << copies_refused
                                << " of them refused by both)");
  BOOST_TEST(accepted > n / 10);
  BOOST_TEST(caller > n / 10);
  BOOST_TEST(copies_checked > 100);
  BOOST_TEST(copies_refused > 10);  // the refusal branch is compared too (measured 104)
}
