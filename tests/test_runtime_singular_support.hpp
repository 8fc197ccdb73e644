#pragma once
// What a law does at and beyond φ = 180°, checked the same way for the catalogue's laws
// (test_runtime_onboard.cpp) and the probe law (test_probe_law_runtime.cpp):
//   - a singular law (ν_v, Θ_ξ, ν*_v, Θ_X: it divides by ν0) refuses, with std::invalid_argument
//     naming |ν0|, its margin and the law, every state within its margin of ν0 = 0, in
//     Law::evaluate, Law::error and the onboard controller (whose state stays as it was); it never
//     returns a non-finite torque; from 150° it converges in the continuous closed loop;
//   - a regular law (N, N*) evaluates at 179.99°, at 180° and beyond, and converges from 179.99°
//     and from ν0 < 0 (200°) to N (N*) = +1: the final ν0 is +1, not −1 (the long way round).
#include "etalon/runtime/flight/onboard_controller.hpp"
#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/flight/require.hpp"
#include "etalon/runtime/simulation/closed_loop.hpp"
#include "tests/test_runtime_scenario.hpp"
#include "tests/test_runtime_support.hpp"

#include <cmath>
#include <limits>
#include <string>

namespace etalon::test {

// The scenario's program and J with the body φ degrees from λ°(0) about a skew axis (ν*(0) = that
// rotation, so ν0(0) = cos(φ/2), negative beyond 180°) and a small rate error.
inline BodyState start_at(const ProgramMotion& program, double phi_deg,
                          const Eigen::Vector3d& rate_error = Eigen::Vector3d(0.02, -0.03, 0.01)) {
  const ProgramSample p0 = program.at(0.0);
  const Eigen::Quaterniond error(
      Eigen::AngleAxisd(phi_deg * M_PI / 180.0, Eigen::Vector3d(1, -2, 0.5).normalized()));
  return {p0.lambda * error, rotate_by_conjugate(error, p0.omega_z) + rate_error};
}

// ν0 = (λ̄°∘λ)0, signed.
inline double nu0(const Eigen::Quaterniond& lambda, const Eigen::Quaterniond& lambda_p) {
  return lambda_p.dot(lambda);
}

// f() must throw std::invalid_argument naming the singularity; the message is returned.
template <class F>
void require_singular_refusal(const Law& law, F&& f, double margin) {
  require_throw_naming(f, {std::string("law ") + law.id(), "singular at phi = 180 deg", "|nu0| = ",
                           "below its margin " + format_number(margin)});
}

inline void check_singular_law_refuses_near_180(const Law& law, const LawGains& gains) {
  BOOST_TEST_REQUIRE(law.singular_at_180());
  BOOST_TEST(law.singularity_margin() == 1e-3);  // the default
  const ConingProgram program = scenario_program();
  const InertiaTensor J(scenario_inertia());
  const ProgramSample p0 = program.at(0.0);
  const Eigen::Vector3d M(0.03, -0.07, 0.02);
  const LawStates z = law.initial_states();
  // 179.99°: |ν0| = cos(89.995°) ≈ 8.7e-5, below 1e-3; the message names its value.
  const BodyState near = start_at(program, 179.99);
  const double near_nu0 = std::abs(nu0(near.lambda, p0.lambda));
  BOOST_TEST(near_nu0 < 1e-4);
  require_singular_refusal(law, [&] { law.evaluate(near.lambda, near.omega_x, p0, z, gains, J, M); }, 1e-3);
  require_singular_refusal(law, [&] { law.error(near.lambda, near.omega_x, p0, z, gains); }, 1e-3);
  require_throw_naming([&] { law.evaluate(near.lambda, near.omega_x, p0, z, gains, J, M); },
                       {"|nu0| = " + format_number(near_nu0)});
  // A margin below |ν0| accepts the state: the margin is the law value's own, not a constant.
  const Law loose = law.with_singularity_margin(1e-5);
  BOOST_TEST(loose.singularity_margin() == 1e-5);
  BOOST_TEST((loose == law));
  const LawOutput out = loose.evaluate(near.lambda, near.omega_x, p0, z, gains, J, M);
  BOOST_TEST(out.torque.allFinite());
  BOOST_TEST(out.torque.norm() > 1.0);  // ~1/ν0: the law's torque blows up towards 180°
  // A stricter margin refuses a state the default accepts (170°: |ν0| = 0.087).
  const BodyState at170 = start_at(program, 170.0);
  BOOST_CHECK_NO_THROW(law.evaluate(at170.lambda, at170.omega_x, p0, z, gains, J, M));
  require_singular_refusal(law.with_singularity_margin(0.1),
                           [&] { law.with_singularity_margin(0.1).evaluate(at170.lambda, at170.omega_x, p0, z, gains, J, M); },
                           0.1);
  // Around 180° (both signs of ν0), with the default margin and with none: either a refusal or a
  // finite torque, never a non-finite one returned.
  for (double margin : {1e-3, 0.0}) {
    const Law l = law.with_singularity_margin(margin);
    for (double phi = 179.9; phi <= 180.1 + 1e-9; phi += 0.005) {
      const BodyState st = start_at(program, phi);
      try {
        const LawOutput o = l.evaluate(st.lambda, st.omega_x, p0, z, gains, J, M);
        BOOST_TEST(o.torque.allFinite(), "phi " << phi << " margin " << margin);
        BOOST_TEST(std::abs(nu0(st.lambda, p0.lambda)) >= margin);
      } catch (const std::invalid_argument& e) {
        BOOST_TEST(std::string(e.what()).find("nu0") != std::string::npos, e.what());
      } catch (const std::runtime_error& e) {  // margin 0 at ν0 = 0 exactly: the kernel's 1/0
        BOOST_TEST(margin == 0.0);
        BOOST_TEST(std::string(e.what()).find("non-finite") != std::string::npos, e.what());
      }
    }
  }
  // Exactly 180° (ν0 = 0 up to rounding) with the default margin: refused.
  const ProgramSample rest{Eigen::Quaterniond::Identity(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  require_singular_refusal(
      law, [&] { law.evaluate(Eigen::Quaterniond(0, 1, 0, 0), Eigen::Vector3d::Zero(), rest, z, gains, J, M); },
      1e-3);
}

inline void check_onboard_refuses_near_180(const Law& law, const LawGains& gains) {
  const ConingProgram program = scenario_program();
  const BodyState near = start_at(program, 179.99);
  OnboardController c(law, gains, InertiaTensor(scenario_inertia()), near.lambda);
  const Eigen::Quaterniond lambda_before = c.lambda();
  const LawStates states_before = c.states();
  require_singular_refusal(
      law, [&] { c.update(0.01, near.omega_x, program.at(0.0), Eigen::Vector3d::Zero()); },
      1e-3);
  for (int i = 0; i < 4; ++i) BOOST_TEST(c.lambda().coeffs()[i] == lambda_before.coeffs()[i]);
  BOOST_TEST((c.states() == states_before));
  // ... and a controller 150° away takes its steps.
  const BodyState far = start_at(program, 150.0);
  OnboardController ok(law, gains, InertiaTensor(scenario_inertia()), far.lambda);
  Eigen::Vector3d U = Eigen::Vector3d::Zero();
  BOOST_CHECK_NO_THROW(U = ok.update(0.01, far.omega_x, program.at(0.0), Eigen::Vector3d::Zero()));
  BOOST_TEST(U.allFinite());
}

// The continuous closed loop (Odeint) from φ degrees for t_end seconds: the last sample, and the
// signed ν0 there.
struct Convergence {
  double initial_nu0;
  double final_nu0;
  double final_mu;  // |μ| (or |y|, |z|) at the end
  double initial_mu;
  double first_sample_nu0;  // ν0 of the loop's own λ(0): on λ°(0)'s hemisphere, ≥ 0
};

inline Convergence converge_from(const Law& law, const LawGains& gains, double phi_deg, double t_end) {
  const ConingProgram program = scenario_program();
  const InertiaTensor J(scenario_inertia());
  const BodyState start = start_at(program, phi_deg);
  const auto samples = simulate_closed_loop({law, gains, J}, program, scenario_disturbance(J), start,
                                            t_end, 1.0, {1e-11, 1e-11});
  const LoopSample& last = samples.back();
  return {nu0(start.lambda, program.at(0.0).lambda), nu0(last.lambda, program.at(last.t).lambda),
          last.mu.norm(), samples.front().mu.norm(), nu0(samples.front().lambda, program.at(0.0).lambda)};
}

}  // namespace etalon::test
