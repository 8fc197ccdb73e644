#define BOOST_TEST_MODULE runtime_gain_design
#include "etalon/runtime/design/exact_transient.hpp"
#include "etalon/runtime/design/gain_design.hpp"
#include "etalon/runtime/flight/require.hpp"
#include "tests/test_runtime_support.hpp"
#include "tests/test_runtime_transient_peaks_support.hpp"

#include <boost/math/tools/minima.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

using namespace etalon;
using etalon::test::require_throw_naming;

namespace {

const double kZetas[] = {0.05, 0.2, 0.45, 0.7071, 0.9, 0.999, 1.0, 1.001, 1.5, 3.0};
const double kBands[] = {0.02, 0.05};

// a(t) of the canonical response μ(0) = (1, 0, 0, 0), μ̇(0) = 0.
double canonical(const ScalarGains& g, double t) {
  return ScalarTransient(g, Eigen::Vector4d(1, 0, 0, 0), Eigen::Vector4d::Zero()).mu(t)[0];
}

// max_t −a(t) by brute force on the exact transient: a fine grid, then Brent on the best cell.
double brute_force_overshoot(const ScalarGains& g, double t_end) {
  const int n = 20000;
  double best = 0, best_t = 0;
  for (int i = 0; i <= n; ++i) {
    const double t = t_end * i / n;
    if (-canonical(g, t) > best) best = -canonical(g, t), best_t = t;
  }
  if (best == 0) return 0;
  std::uintmax_t it = 200;
  const double h = t_end / n;
  const auto r = boost::math::tools::brent_find_minima([&](double t) { return canonical(g, t); },
                                                       best_t - h, best_t + h, 40, it);
  return -r.second;
}

}  // namespace

BOOST_AUTO_TEST_CASE(gains_from_damping_round_trip) {
  for (double zeta : kZetas)
    for (double wn : {1e-3, 0.37, 1.0, 12.5}) {
      const ScalarGains g = gains_from_damping(zeta, wn);
      BOOST_TEST(g.p0() == 2 * zeta * wn, boost::test_tools::tolerance(1e-15));
      BOOST_TEST(g.q0() == wn * wn, boost::test_tools::tolerance(1e-15));
      const Damping d = damping_of(g);
      BOOST_TEST(d.zeta == zeta, boost::test_tools::tolerance(1e-14));
      BOOST_TEST(d.omega_n == wn, boost::test_tools::tolerance(1e-14));
      const Regime expected =
          zeta < 1 ? Regime::underdamped : zeta == 1 ? Regime::critical : Regime::overdamped;
      BOOST_TEST(g.regime() == expected);
    }
}

BOOST_AUTO_TEST_CASE(overshoot_is_the_exact_transients_extremum) {
  for (double zeta : kZetas) {
    const ScalarGains g = gains_from_damping(zeta, 0.8);
    const double brute = brute_force_overshoot(g, 40.0);
    BOOST_TEST_MESSAGE("zeta " << zeta << ": overshoot " << overshoot(g) << ", brute force "
                               << brute);
    BOOST_TEST(overshoot(g) == brute, boost::test_tools::tolerance(1e-12));
    if (zeta < 1) {
      const double os = overshoot(g);
      BOOST_TEST(damping_for_overshoot(os) == zeta, boost::test_tools::tolerance(1e-12));
    } else {
      BOOST_TEST(overshoot(g) == 0.0);
    }
  }
  BOOST_TEST(damping_for_overshoot(0.0) == 1.0);
}

BOOST_AUTO_TEST_CASE(settling_time_meets_its_definition_on_the_exact_transient) {
  // T_s is the last time |a| = band: |a(T_s)| = band, |a| ≤ band after it, > band just before.
  for (double band : kBands)
    for (double zeta : kZetas) {
      const ScalarGains g = gains_from_damping(zeta, 1.7);
      const double ts = settling_time(g, band);
      BOOST_TEST(std::abs(canonical(g, ts)) == band, boost::test_tools::tolerance(1e-9));
      double after = 0;
      for (int i = 1; i <= 20000; ++i)
        after = std::max(after, std::abs(canonical(g, ts * (1 + 10.0 * i / 20000))));
      BOOST_TEST(after <= band * (1 + 1e-12));
      BOOST_TEST(std::abs(canonical(g, ts * (1 - 1e-7))) > band);
      // The classic envelope estimate −ln(band)/(ζ ω_n) (4/(ζω_n) at 2 %) for comparison only.
      const double envelope = -std::log(band) / (zeta * 1.7);
      BOOST_TEST_MESSAGE("band " << band << " zeta " << zeta << ": T_s = " << ts
                                 << " s, envelope estimate " << envelope << " s (error "
                                 << 100 * (envelope - ts) / ts << " %)");
      BOOST_TEST(normalized_settling_time(zeta, band) == ts * 1.7,
                 boost::test_tools::tolerance(1e-12));
    }
  // Known values: critical damping, (1 + x) e^{-x} = band: x = 5.833922 (2 %), 4.743865 (5 %).
  BOOST_TEST(normalized_settling_time(1.0, 0.02) == 5.83392170191739, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(normalized_settling_time(1.0, 0.05) == 4.743864518390578, boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(settling_and_overshoot_design_reproduces_the_request) {
  for (double band : kBands)
    for (double ts : {0.5, 7.0, 300.0})
      for (double os : {0.0, 0.01, 0.043, 0.1, 0.3, 0.7}) {
        const ScalarGains g = gains_for_settling_and_overshoot(ts, band, os);
        BOOST_TEST(settling_time(g, band) == ts, boost::test_tools::tolerance(1e-10));
        BOOST_TEST(overshoot(g) == os, boost::test_tools::tolerance(1e-10));
        if (os == 0) BOOST_TEST(g.regime() == Regime::critical);
      }
  const ScalarGains g = gains_for_settling(5.0, 0.05, 2.0);
  BOOST_TEST(damping_of(g).zeta == 2.0, boost::test_tools::tolerance(1e-14));
  BOOST_TEST(settling_time(g, 0.05) == 5.0, boost::test_tools::tolerance(1e-10));
}

BOOST_AUTO_TEST_CASE(designed_settling_and_overshoot_hold_in_simulation) {
  // The canonical start on the demanding scenario: 150° error, no rate error (ω_X(0) tracks the
  // program), coning program, non-diagonal J, disturbance. The simulated μ must settle into the
  // band at the designed time and overshoot by the designed amount.
  const double ts = 9.0, band = 0.02, os = 0.12, h = 0.005;
  const ScalarGains g = gains_for_settling_and_overshoot(ts, band, os);
  for (const Law& law : test::design_laws()) {
    DesignScenario sc = test::demanding_scenario(law);
    const ProgramSample p0 = sc.program->at(0);
    const Eigen::Quaterniond error(
        Eigen::AngleAxisd(150.0 * M_PI / 180, Eigen::Vector3d(0.3, 1, -0.6).normalized()));
    sc.initial.lambda = p0.lambda * error;
    // Zero rate error: δω_X = ω_X − ω_Z° (N) or Δω_X = ω_X − ν̄*∘ω_Z°∘ν* (N*) vanishes.
    sc.initial.omega_x = test::rate_for_error(law, sc.initial.lambda, p0, Eigen::Vector3d::Zero());
    const TransientStart start =
        transient_start(law, g, sc.initial.lambda, sc.initial.omega_x, p0);
    BOOST_TEST(start.mu_dot.norm() < 1e-15);  // canonical: no rate error
    const Eigen::Vector4d mu0 = start.mu;
    const std::vector<LoopSample> samples =
        test::simulated_peaks(sc, g, 1.5 * ts, h).samples;
    // Samples strictly before T_s (one step at most) are outside the band, none after it; at
    // T_s itself |μ| equals the band edge.
    double last_outside = 0, max_after = 0, at_ts = -1, sim_overshoot = 0;
    for (const LoopSample& s : samples) {
      const double rel = s.mu.norm() / mu0.norm();
      if (s.t < ts - 1e-9 && rel > band) last_outside = s.t;
      if (s.t > ts + 1e-9) max_after = std::max(max_after, rel);
      if (std::abs(s.t - ts) < 1e-9) at_ts = rel;
      sim_overshoot = std::max(sim_overshoot, -s.mu.dot(mu0) / mu0.squaredNorm());
    }
    BOOST_TEST_MESSAGE(test::label(law) << ": designed T_s " << ts << " s, overshoot " << os
                                    << "; simulated: last sample outside the band " << last_outside
                                    << " s, |mu(T_s)|/|mu0| - band " << at_ts - band
                                    << ", max after T_s " << max_after << ", overshoot - designed "
                                    << sim_overshoot - os);
    BOOST_TEST(last_outside > ts - h - 1e-9);
    BOOST_TEST(max_after <= band * (1 + 1e-8));
    BOOST_TEST(at_ts == band, boost::test_tools::tolerance(1e-7));
    BOOST_TEST(sim_overshoot == os, boost::test_tools::tolerance(1e-5));
  }
}

BOOST_AUTO_TEST_CASE(marginal_and_unstable_requests_say_so) {
  require_throw_naming<UnstableRequest>([] { gains_from_damping(0.0, 1.0); }, {"zeta = 0", "marginal"});
  require_throw_naming<UnstableRequest>([] { gains_from_damping(-0.3, 1.0); }, {"zeta = -0.3", "unstable"});
  require_throw_naming<UnstableRequest>([] { gains_from_damping(0.7, 0.0); }, {"omega_n = 0", "marginal"});
  require_throw_naming<UnstableRequest>([] { gains_from_damping(0.7, -2.0); }, {"omega_n = -2", "unstable"});
  require_throw_naming<UnstableRequest>([] { damping_for_overshoot(1.0); }, {"overshoot = 1", "marginal"});
  require_throw_naming<UnstableRequest>([] { damping_for_overshoot(1.5); }, {"overshoot = 1.5", "unstable"});
  require_throw_naming<UnstableRequest>(
      [] { gains_for_settling(std::numeric_limits<double>::infinity(), 0.02, 1.0); },
      {"settling time = inf", "marginal"});
  require_throw_naming<UnstableRequest>([] { gains_for_settling(3.0, 0.02, 0.0); }, {"zeta = 0"});
}

BOOST_AUTO_TEST_CASE(bad_inputs_are_named) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  require_throw_naming([&] { gains_from_damping(nan, 1.0); }, {"zeta", "nan"});
  require_throw_naming([&] { gains_from_damping(1.0, nan); }, {"omega_n", "nan"});
  require_throw_naming([&] { gains_from_damping(std::numeric_limits<double>::infinity(), 1.0); },
                       {"zeta", "inf"});
  require_throw_naming([&] { damping_for_overshoot(-0.1); }, {"overshoot", "-0.1"});
  require_throw_naming([&] { damping_for_overshoot(nan); }, {"overshoot", "nan"});
  for (double band : {0.0, 1.0, -0.02, nan})
    require_throw_naming([&] { settling_time(ScalarGains(1, 1), band); },
                         {"settling band", format_number(band)});
  require_throw_naming([&] { gains_for_settling(0.0, 0.02, 1.0); }, {"settling time", "0"});
  require_throw_naming([&] { gains_for_settling(-4.0, 0.02, 1.0); }, {"settling time", "-4"});
  require_throw_naming([&] { gains_for_settling(nan, 0.02, 1.0); }, {"settling time", "nan"});
  require_throw_naming([&] { gains_for_settling(1e-300, 0.02, 1.0); }, {"too large"});
}
