// The sign choice of the error quaternion on Simbody: the Simbody loop starts on λ°(0)'s
// hemisphere, as the onboard controller and the runtime continuous loop do, so from λ = −λ° at
// rest nothing moves and from 200° the body turns the short way (160°), and Simbody agrees with
// the runtime loop along the way.
#define BOOST_TEST_MODULE verify_simbody_hemisphere
#include <boost/test/unit_test.hpp>

#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/simulation/closed_loop.hpp"
#include "verify/crosscheck.hpp"
#include "verify/simbody_closed_loop.hpp"

#include <Eigen/Dense>

#include <cmath>
#include <memory>
#include <vector>

namespace {

const Eigen::Quaterniond kProgram(Eigen::AngleAxisd(0.4, Eigen::Vector3d(0, 1, 1).normalized()));

Eigen::Matrix3d inertia() {
  Eigen::Matrix3d J;
  J << 12.0, 0.8, -0.5, 0.8, 9.0, 0.3, -0.5, 0.3, 7.0;
  return J;
}

double error_deg(const Eigen::Quaterniond& lambda) {
  return 2 * std::acos(std::min(1.0, std::abs(kProgram.dot(lambda)))) * 180 / M_PI;
}

std::vector<etalon::Law> regular_laws() {
  std::vector<etalon::Law> out;
  for (const etalon::Law& law : etalon::Law::catalogue())
    if (!law.singular_at_180() && law.gain_structure() == etalon::GainStructure::scalar) out.push_back(law);
  BOOST_TEST_REQUIRE(!out.empty(), "no regular law with scalar gains in the catalogue");
  return out;
}

}  // namespace

BOOST_AUTO_TEST_CASE(simbody_starts_on_the_program_hemisphere_and_turns_the_short_way) {
  const Eigen::Vector3d axis = Eigen::Vector3d(1, -2, 0.5).normalized();
  for (const etalon::Law& law : regular_laws()) {
    BOOST_TEST_CONTEXT(law.id()) {
      for (double phi : {200.0, 360.0}) {  // 360°: λ = −λ°
        const Eigen::Quaterniond lambda0 =
            kProgram * etalon::make_quaternion(std::cos(phi * M_PI / 360), std::sin(phi * M_PI / 360) * axis);
        etalon::ClosedLoopConfig cfg;
        cfg.law = law;
        cfg.gains = etalon::ScalarGains(1.0, 0.25);
        cfg.inertia = inertia();
        cfg.program = std::make_shared<etalon::RestProgram>(kProgram);
        cfg.lambda0 = lambda0;
        cfg.duration = 60.0;
        cfg.output_interval = 1.0;
        std::vector<etalon::ClosedLoopSample> out;
        etalon::run_closed_loop(cfg, [&](const etalon::ClosedLoopSample& x, bool at_output) {
          if (at_output) out.push_back(x);
        });
        const auto runtime = etalon::simulate_closed_loop(
            {law, cfg.gains, etalon::InertiaTensor(inertia())}, etalon::RestProgram(kProgram),
            [](double, const Eigen::Quaterniond&, const Eigen::Vector3d&) -> Eigen::Vector3d {
              return Eigen::Vector3d::Zero();
            },
            {lambda0, Eigen::Vector3d::Zero()}, 60.0, 1.0);
        BOOST_TEST_REQUIRE(out.size() == runtime.size());
        const double short_way = std::min(phi, 360.0 - phi);
        double worst = 0, gap = 0;
        for (std::size_t i = 0; i < out.size(); ++i) {
          BOOST_TEST(out[i].lambda.dot(kProgram) >= -1e-12, "t " << out[i].t);  // the chosen sign
          worst = std::max(worst, error_deg(out[i].lambda));
          gap = std::max(gap, (out[i].lambda.coeffs() - runtime[i].lambda.coeffs()).norm());
          BOOST_TEST(std::isfinite(out[i].s));
        }
        BOOST_TEST_MESSAGE(law.id() << " from " << phi << " deg: worst error " << worst
                                    << " deg, final " << error_deg(out.back().lambda)
                                    << " deg, |Simbody - runtime| " << gap);
        BOOST_TEST(worst <= short_way + 1e-6);
        BOOST_TEST(error_deg(out.back().lambda) < 1e-6);
        BOOST_TEST(out.back().lambda.dot(kProgram) > 0.999999);
        BOOST_TEST(gap < 1e-6);
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(crosscheck_from_beyond_180_follows_the_exact_transient_of_the_chosen_hemisphere) {
  // The cross-check's own scenario (coning program, disturbance, rate error) from 200° and 340°:
  // Simbody and the exact transient (transient_start) both start on λ°(0)'s hemisphere, so they
  // agree to the cross-check's tolerance, and μ(0) is that of ν0(0) ≥ 0.
  etalon::CrosscheckScenario sc = etalon::default_scenario();
  sc.duration = 60.0;
  for (const etalon::Law& law : regular_laws()) {
    BOOST_TEST_CONTEXT(law.id()) {
      for (double phi : {200.0, 340.0}) {
        const etalon::CrosscheckCase c(law, "critical", etalon::regime_gains(etalon::Regime::critical), phi);
        const etalon::CrosscheckResult r = etalon::run_crosscheck_case(sc, c);
        BOOST_TEST_MESSAGE(law.id() << " from " << phi << " deg: max |mu_sim - mu_exact| " << r.max_mu_error
                                    << ", final |mu| " << r.final_mu);
        BOOST_TEST(r.passed(), "max |mu_sim - mu_exact| = " << r.max_mu_error);
        BOOST_TEST(r.final_mu < 1e-6);
        // μ(0) of the hemisphere chosen: |μ0(0) + 1| = |ν0(0)| = |cos(φ/2)| with ν0(0) ≥ 0.
        BOOST_TEST(r.rows.front().mu[0] + 1 >= 0.0);
      }
    }
  }
}
