#define BOOST_TEST_MODULE runtime_realism_oracles
// Independent oracles for the realism layer (PlantTruth: actuator limits, the plant's own inertia):
// the loops against truths that come neither from actuator.cpp nor from the loops' integrators —
//  - the balance of the inertial angular momentum, H = λ∘(J ω_X)∘λ̄, whose rate is the delivered
//    torque turned to inertial axes, so |H(t) − H(0)| ≤ max|U_X| t under a torque limit;
//  - a slew about a principal axis, where the saturated loop is a scalar ODE integrated here
//    (Odeint's fehlberg78 at 1e-14) with its own location of the clip's switches (bisection on
//    |U| − U_max over the smooth continuation of each mode);
//  - the box and rate limits of the sampled loop from their definitions at every control step,
//    against the command of a twin OnboardController given the same samples;
//  - an inertia error J_plant = (1 + δ) J_model on one axis: the scalar ODE, and the first-order
//    perturbation of the reference form (the sensitivity equation, solved here) it predicts.
// Each check also runs against a deliberately wrong input (a looser limit, no limit, the other
// rotation convention) and must reject it: the oracle is shown to bite. The figures in comments
// are this suite's measurements (Release, x86-64); the tolerances are at most 10× them.
#include "etalon/runtime/flight/onboard_controller.hpp"
#include "etalon/runtime/flight/program_motion.hpp"
#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/simulation/actuator.hpp"
#include "etalon/runtime/simulation/closed_loop.hpp"
#include "etalon/runtime/simulation/odeint.hpp"
#include "etalon/runtime/simulation/onboard_loop.hpp"
#include "tests/test_runtime_scenario.hpp"
#include "tests/test_runtime_support.hpp"

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <vector>

using namespace etalon;

namespace {

namespace odeint = boost::numeric::odeint;

ExternalTorque no_torque() {
  return [](double, const Eigen::Quaterniond&, const Eigen::Vector3d&) { return Eigen::Vector3d::Zero().eval(); };
}

const Eigen::Quaterniond kIdentity = Eigen::Quaterniond::Identity();

// ---------------------------------------------------------------------------------------------
// Angular momentum.

// The start of test_runtime_plant_truth's saturated slew: 166° about a skew axis, at rest.
BodyState skew_slew_start() {
  return {Eigen::Quaterniond(Eigen::AngleAxisd(2.9, Eigen::Vector3d(1, 2, -1).normalized())), Eigen::Vector3d::Zero()};
}

// The inertial angular momentum. 2 λ̇ = λ∘ω_X (rigid_body.hpp, docs/math.md sec. 1): λ takes body axes to
// inertial ones, v_ξ = λ∘v_X∘λ̄, which is Eigen's q * v. With `conjugate` the other convention
// λ̄∘v_X∘λ (wrong here), to show the balance tells them apart.
Eigen::Vector3d inertial(const Eigen::Quaterniond& lambda, const Eigen::Vector3d& v, bool conjugate = false) {
  return conjugate ? lambda.conjugate() * v : lambda * v;
}

struct MomentumFigures {
  double bound_excess = -INFINITY;  // max over samples of |H(t) − H(0)| − c U_max t
  double bound_ratio = 0;           // max over samples of |H(t) − H(0)| / (c U_max t)
  double balance = 0;               // max |H(t) − H(0) − ∫ λ∘U∘λ̄ dt| (composite trapezoid)
  double peak_torque = 0;           // max |U_X| (norm) or max |U_i| (box) delivered
};

// c = 1 for a norm limit, √3 for a box (|U| ≤ √3 max|U_i|).
MomentumFigures momentum_figures(const std::vector<LoopSample>& samples, const Eigen::Matrix3d& J, double U_max,
                                 ActuatorLimits::Kind kind, bool conjugate = false) {
  const double c = kind == ActuatorLimits::Kind::box ? std::sqrt(3.0) : 1.0;
  MomentumFigures f;
  const Eigen::Vector3d H0 = inertial(samples[0].lambda, J * samples[0].omega_x, conjugate);
  Eigen::Vector3d integral = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const LoopSample& s = samples[k];
    if (k > 0) {
      const LoopSample& a = samples[k - 1];
      integral += 0.5 * (s.t - a.t) *
                  (inertial(a.lambda, a.torque, conjugate) + inertial(s.lambda, s.torque, conjugate));
    }
    const Eigen::Vector3d dH = inertial(s.lambda, J * s.omega_x, conjugate) - H0;
    if (s.t > 0) {
      f.bound_excess = std::max(f.bound_excess, dH.norm() - c * U_max * s.t);
      f.bound_ratio = std::max(f.bound_ratio, dH.norm() / (c * U_max * s.t));
    }
    f.balance = std::max(f.balance, (dH - integral).norm());
    f.peak_torque = std::max(f.peak_torque, kind == ActuatorLimits::Kind::box ? s.torque.cwiseAbs().maxCoeff()
                                                                               : s.torque.norm());
  }
  return f;
}

// ---------------------------------------------------------------------------------------------
// One principal axis. A program at rest at the identity, diagonal J, λ = (cos φ/2, sin φ/2, 0, 0),
// ω_X = (ω, 0, 0): ω × Jω = 0, every law's torque lies along x and the body stays on the axis, so
// the loop is J11 φ'' = clip(U(φ, φ', s, ω0)) with the law's states beside it. On one axis the
// norm limit and the box limit are the same clip, |U| ≤ U_max.

using AxisState = std::array<double, 4>;  // φ, ω = φ', s, ω0 (zeros for a law without states)

struct AxisCommand {
  double torque;      // U along x
  double s_dot;       // the law's state rates
  double omega0_dot;
};
using AxisLaw = std::function<AxisCommand(const AxisState&)>;

Eigen::Quaterniond axis_attitude(double phi) { return {std::cos(0.5 * phi), std::sin(0.5 * phi), 0, 0}; }
double axis_angle(const Eigen::Quaterniond& lambda) { return 2 * std::atan2(lambda.x(), lambda.w()); }

// (2.11) reduced by hand from its reference form (1.1), ÿ + p0 ẏ + q0 y = 0 for y = ν_v·i1 = sin(φ/2):
// ẏ = (φ'/2) cos(φ/2), ÿ = (φ''/2) cos(φ/2) − (φ'²/4) sin(φ/2), hence
//   φ'' = −p0 φ' − 2 q0 tan(φ/2) + (φ'²/2) tan(φ/2),   U = J11 φ''.
// The law is not evaluated (single_axis_reduction_of_2_11_is_its_reference_form checks the two agree).
AxisLaw law_2_11_by_hand(double J11, const ScalarGains& g) {
  return [J11, p = g.p0(), q = g.q0()](const AxisState& x) {
    const double w = x[1], tan_half = std::tan(0.5 * x[0]);
    return AxisCommand{J11 * (-p * w - 2 * q * tan_half + 0.5 * w * w * tan_half), 0, 0};
  };
}

// A law's own torque and state rates at a single-axis state: the law evaluated only at states this
// suite integrates (for a regular law, whose s, ω0 this suite carries along).
AxisLaw law_on_axis(const Law& law, const LawGains& gains, const InertiaTensor& J) {
  return [law, gains, J](const AxisState& x) {
    const LawOutput o = law.evaluate(axis_attitude(x[0]), Eigen::Vector3d(x[1], 0, 0),
                                     ProgramSample{kIdentity, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()},
                                     LawStates(x[2], x[3]), gains, J, Eigen::Vector3d::Zero());
    return AxisCommand{o.torque[0], o.state_rate[0], o.state_rate[1]};
  };
}

struct AxisRun {
  std::vector<double> t;
  std::vector<AxisState> x;
  std::vector<int> mode;          // at each sample: 0 free, ±1 on the clip (the mode of the interval after t)
  std::vector<double> switches;   // the clip's switch times
  double saturated_time = 0;      // the measure of the set where the clip is active
};

// J_plant φ'' = clip(U) as a switched system: mode 0 (U delivered) or ±1 (±U_max delivered), each
// smooth; a switch is the zero of |U| − U_max on the current mode's continuation, by bisection to
// 1e-14 s. Between switches Odeint's controlled fehlberg78 at abs = rel = `tol`.
class ClippedAxis {
 public:
  ClippedAxis(AxisLaw law, double J_plant, double U_max, double tol = 1e-14)
      : law_(std::move(law)), J_(J_plant), U_max_(U_max), tol_(tol) {}

  int mode_at(const AxisState& x) const {
    const double U = law_(x).torque;
    return std::abs(U) > U_max_ ? (U > 0 ? 1 : -1) : 0;
  }

  AxisState advance(AxisState x, double t0, double t1, int mode) const {
    if (!(t1 > t0)) return x;
    const auto rhs = [&](const AxisState& y, AxisState& dy, double) {
      const AxisCommand c = law_(y);
      dy = {y[1], (mode == 0 ? c.torque : mode * U_max_) / J_, c.s_dot, c.omega0_dot};
    };
    auto stepper = odeint::make_controlled<odeint::runge_kutta_fehlberg78<AxisState>>(tol_, tol_);
    odeint::integrate_adaptive(stepper, rhs, x, t0, t1, t1 - t0);  // the step the tolerance allows
    return x;
  }

  // Where, in (t0, t1], the flow of `mode` from x at t0 leaves that mode (mode_at changes); t1 if it
  // is still in it at t1 (a leave and return within t1 − t0 is not seen: grids of 5 ms).
  double leave_time(const AxisState& x, double t0, double t1, int mode) const {
    if (mode_at(advance(x, t0, t1, mode)) == mode) return t1;
    double lo = t0, hi = t1;
    for (int i = 0; i < 200 && hi - lo > 1e-14; ++i) {
      const double mid = 0.5 * (lo + hi);
      (mode_at(advance(x, t0, mid, mode)) == mode ? lo : hi) = mid;
    }
    return hi;
  }

  AxisRun fly(const AxisState& x0, double t_end, double output_interval, double grid = 5e-3) const {
    const auto outputs = static_cast<std::size_t>(std::floor(t_end / output_interval * (1 + 1e-9)));
    const int sub = std::max(1, static_cast<int>(std::lround(output_interval / grid)));
    AxisRun r;
    AxisState x = x0;
    double t = 0;
    int mode = mode_at(x);
    r.t.push_back(0), r.x.push_back(x), r.mode.push_back(mode);
    for (std::size_t k = 0; k < outputs; ++k) {
      for (int j = 1; j <= sub; ++j) {
        const double target = (static_cast<double>(k) + static_cast<double>(j) / sub) * output_interval;
        while (t < target) {
          const double end = leave_time(x, t, target, mode);
          x = advance(x, t, end, mode);
          if (mode != 0) r.saturated_time += end - t;
          t = end;
          const int next = mode_at(x);
          if (next != mode) r.switches.push_back(t), mode = next;
        }
      }
      r.t.push_back(t), r.x.push_back(x), r.mode.push_back(mode);
    }
    return r;
  }

 private:
  AxisLaw law_;
  double J_, U_max_, tol_;
};

AxisState loop_axis_state(const LoopSample& s) { return {axis_angle(s.lambda), s.omega_x[0], s.s, s.omega0}; }

struct AxisComparison {
  double angle = 0, rate = 0, states = 0;  // max over samples of |loop − oracle|
  double off_axis = 0;                     // max |λ2|, |λ3|, |ω2|, |ω3| of the loop
  int flag_mismatches = 0;                 // samples whose saturated flag is not the oracle's mode
                                           // (samples within 1e-6 s of an oracle switch skipped)
};

AxisComparison compare(const std::vector<LoopSample>& loop, const AxisRun& oracle) {
  AxisComparison c;
  BOOST_TEST_REQUIRE(loop.size() == oracle.t.size());
  for (std::size_t k = 0; k < loop.size(); ++k) {
    const LoopSample& s = loop[k];
    BOOST_TEST_REQUIRE(std::abs(s.t - oracle.t[k]) < 1e-12);
    c.angle = std::max(c.angle, std::abs(axis_angle(s.lambda) - oracle.x[k][0]));
    c.rate = std::max(c.rate, std::abs(s.omega_x[0] - oracle.x[k][1]));
    c.states = std::max({c.states, std::abs(s.s - oracle.x[k][2]), std::abs(s.omega0 - oracle.x[k][3])});
    c.off_axis = std::max({c.off_axis, std::abs(s.lambda.y()), std::abs(s.lambda.z()), std::abs(s.omega_x[1]),
                           std::abs(s.omega_x[2])});
    bool near_switch = false;
    for (double ts : oracle.switches) near_switch = near_switch || std::abs(ts - s.t) < 1e-6;
    if (!near_switch && s.saturated != (oracle.mode[k] != 0)) ++c.flag_mismatches;
  }
  return c;
}

// The loop's own switch times and saturated time: between two loop samples whose saturated flags
// differ, the zero of |U| − U_max on the flow of the earlier sample's mode from the loop's state at
// that sample (the loop's trajectory meets the switching surface there; what the loop did before
// the sample is in its state).
struct LoopSwitches {
  std::vector<double> switches;
  double saturated_time = 0;
};

LoopSwitches loop_switches(const std::vector<LoopSample>& loop, const ClippedAxis& axis) {
  LoopSwitches r;
  double entered = loop.front().saturated ? 0.0 : -1.0;
  for (std::size_t k = 0; k + 1 < loop.size(); ++k) {
    if (loop[k].saturated == loop[k + 1].saturated) continue;
    const AxisState x = loop_axis_state(loop[k]);
    const double ts = axis.leave_time(x, loop[k].t, loop[k + 1].t, axis.mode_at(x));
    r.switches.push_back(ts);
    if (loop[k + 1].saturated) {
      entered = ts;
    } else {
      r.saturated_time += ts - entered;
      entered = -1;
    }
  }
  if (entered >= 0) r.saturated_time += loop.back().t - entered;
  return r;
}

LoopSetup axis_setup(const Law& law, const LawGains& gains, const Eigen::Matrix3d& J, double U_max,
                     ActuatorLimits::Kind kind) {
  LoopSetup setup{law, gains, InertiaTensor(J)};
  setup.plant.actuator = ActuatorLimits{kind, U_max};
  return setup;
}

Eigen::Matrix3d diagonal(double a, double b, double c) { return Eigen::Vector3d(a, b, c).asDiagonal(); }

}  // namespace

// ---------------------------------------------------------------------------------------------

// With no external torque Ḣ = λ∘U_X∘λ̄ (Euler's equations turned to inertial axes: the gyroscopic
// term is the rotation of the body frame), so a limit |U_X| ≤ U_max bounds |H(t) − H(0)| by U_max t,
// a box |U_i| ≤ U_max by √3 U_max t, and H(t) − H(0) is the integral of the delivered torque turned.
BOOST_AUTO_TEST_CASE(limited_torque_bounds_the_inertial_angular_momentum) {
  const Law law = Law::find("(5.7)-(5.12)");
  const Eigen::Matrix3d J = test::scenario_inertia();
  const RestProgram rest(kIdentity);
  const double U_max = 1.0;
  for (const ActuatorLimits::Kind kind : {ActuatorLimits::Kind::norm, ActuatorLimits::Kind::box})
    BOOST_TEST_CONTEXT((kind == ActuatorLimits::Kind::box ? "box" : "norm")) {
      LoopSetup setup{law, ScalarGains(1.0, 0.25), InertiaTensor(J)};
      setup.plant.actuator = ActuatorLimits{kind, U_max};
      const auto samples = simulate_closed_loop(setup, rest, no_torque(), skew_slew_start(), 60, 1e-3);
      const MomentumFigures f = momentum_figures(samples, J, U_max, kind);
      const MomentumFigures wrong = momentum_figures(samples, J, U_max, kind, true);
      const MomentumFigures tighter = momentum_figures(samples, J, 0.999 * U_max, kind);
      setup.plant.actuator = ActuatorLimits{};
      const auto free = simulate_closed_loop(setup, rest, no_torque(), skew_slew_start(), 60, 0.01);
      const MomentumFigures unlimited = momentum_figures(free, J, U_max, kind);
      BOOST_TEST_MESSAGE((kind == ActuatorLimits::Kind::box ? "box" : "norm")
                         << ": max |dH| - c U t = " << f.bound_excess
                         << ", 1 - max |dH|/(c U t) = " << 1 - f.bound_ratio
                         << ", peak torque - U_max = " << f.peak_torque - U_max
                         << ", balance " << f.balance << " (other convention " << wrong.balance
                         << "); unlimited loop: max |dH|/(c U t) = " << unlimited.bound_ratio
                         << "; bound at 0.999 U_max exceeded by " << tighter.bound_excess);
      // Measured (before and after the event rewrite of closed_loop.cpp alike): max |ΔH|/(c U_max t)
      // = 1 − 2.2e-16 (norm), 1 + 2.2e-16 (box: rounding, at the first samples, where every axis is
      // on the limit and the torque has not yet turned); the delivered |U| exceeds U_max by one ulp
      // (2.2e-16, the norm's scaling U·(U_max/|U|)); balance 2.3e-7 (norm), 2.2e-7 (box): the
      // trapezoid's error on the 1-ms grid, O(h²) (2.3e-5 on a 10-ms grid).
      BOOST_TEST(f.bound_ratio <= 1 + 1e-15);
      BOOST_TEST(f.peak_torque <= U_max * (1 + 4.5e-16));
      BOOST_TEST(f.balance < 2e-6);
      // The checks bite: the other rotation convention breaks the balance (measured 4.5 norm, 6.1
      // box, N m s), the unlimited loop breaks the bound (ratio 4.9 norm, 2.8 box), and the bound is
      // reached, so an actuator delivering 0.1 % more than its limit fails it (the bound for
      // 0.999 U_max is exceeded by 1.6e-3 norm, 8.7e-4 box).
      BOOST_TEST(wrong.balance > 1.0);
      BOOST_TEST(unlimited.bound_ratio > 2.0);
      BOOST_TEST(f.bound_ratio > 1 - 1e-15);
      BOOST_TEST(tighter.bound_excess > 0.0);
      if (kind == ActuatorLimits::Kind::box) BOOST_TEST(f.peak_torque == U_max);  // the box is reached
    }
}

// The single-axis reduction the oracles below integrate is the law's: (2.11)'s torque from its
// reference form by hand equals Law::evaluate on the axis (and is along the axis).
BOOST_AUTO_TEST_CASE(single_axis_reduction_of_2_11_is_its_reference_form) {
  const Law law = Law::find("(2.11)");
  const ScalarGains g(1.2, 0.8);
  const Eigen::Matrix3d J = diagonal(10, 14, 18);
  const AxisLaw by_hand = law_2_11_by_hand(J(0, 0), g);
  double worst = 0;
  for (double phi = -2.8; phi <= 2.8; phi += 0.2)
    for (double w = -1.5; w <= 1.5; w += 0.25) {
      const AxisState x{phi, w, 0, 0};
      const LawOutput o = law.evaluate(axis_attitude(phi), Eigen::Vector3d(w, 0, 0),
                                       ProgramSample{kIdentity, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()},
                                       law.initial_states(), g, InertiaTensor(J), Eigen::Vector3d::Zero());
      const double U = by_hand(x).torque;
      worst = std::max(worst, std::abs(o.torque[0] - U) / std::max(1.0, std::abs(U)));
      BOOST_TEST(std::abs(o.torque[1]) + std::abs(o.torque[2]) == 0.0);
    }
  BOOST_TEST_MESSAGE("(2.11) on one axis: max |U_law - U_by_hand| / max(1, |U|) = " << worst);
  BOOST_TEST(worst < 1e-14);  // measured 4.4e-15
}

// The saturated slew about a principal axis: the loop (norm and box limit alike) against the
// scalar ODE with its switches located, for (2.11) with the torque formed by hand and for
// (5.7)-(5.12) with the law's own torque and states at the oracle's states. The event-located
// loop agrees to ~1e-12; a loop that steps over the switches is off by ~1e-7.
BOOST_AUTO_TEST_CASE(saturated_single_axis_slew_is_the_clipped_scalar_ode) {
  const Eigen::Matrix3d J = diagonal(10, 14, 18);
  struct Case {
    const char* law;
    LawGains gains;
    double phi0, U_max, t_end;
    bool by_hand;
  };
  const Case cases[] = {{"(2.11)", ScalarGains(1.2, 0.8), 2.0, 2.0, 30, true},
                        {"(5.7)-(5.12)", ScalarGains(1.0, 0.25), 2.9, 1.0, 60, false}};
  const RestProgram rest(kIdentity);
  for (const Case& c : cases) {
    const Law law = Law::find(c.law);
    const AxisLaw torque = c.by_hand ? law_2_11_by_hand(J(0, 0), c.gains.scalar())
                                     : law_on_axis(law, c.gains, InertiaTensor(J));
    const ClippedAxis oracle(torque, J(0, 0), c.U_max);
    const LawStates z0 = law.initial_states();
    const AxisState x0{c.phi0, 0, z0[0], z0[1]};
    const AxisRun truth = oracle.fly(x0, c.t_end, 0.1);
    // The oracle's own integration error: the same run at 1e-15 on a 2-ms grid (other steps).
    const AxisRun other = ClippedAxis(torque, J(0, 0), c.U_max, 1e-15).fly(x0, c.t_end, 0.1, 2e-3);
    double self = std::abs(other.saturated_time - truth.saturated_time), self_x = 0;
    for (std::size_t k = 0; k < truth.t.size(); ++k)
      for (int i = 0; i < 4; ++i) self_x = std::max(self_x, std::abs(other.x[k][i] - truth.x[k][i]));
    BOOST_TEST_MESSAGE(c.law << ": oracle at 1e-14 on 5 ms against 1e-15 on 2 ms: state " << self_x
                             << ", saturated time " << self << " s");
    self = std::max(self, self_x);
    BOOST_TEST_REQUIRE(truth.switches.size() >= 2u);  // into the clip and out again
    BOOST_TEST(self < 1e-11);  // measured 5.2e-14 (2.11), 1.2e-12 (5.7: its saturated time; state 1.9e-13)
    for (const ActuatorLimits::Kind kind : {ActuatorLimits::Kind::norm, ActuatorLimits::Kind::box})
      BOOST_TEST_CONTEXT(c.law << (kind == ActuatorLimits::Kind::box ? " box" : " norm")) {
        const LoopSetup setup = axis_setup(law, c.gains, J, c.U_max, kind);
        const auto loop = simulate_closed_loop(setup, rest, no_torque(),
                                               {axis_attitude(c.phi0), Eigen::Vector3d::Zero()}, c.t_end, 0.1);
        const AxisComparison d = compare(loop, truth);
        const LoopSwitches ls = loop_switches(loop, oracle);
        double switch_gap = ls.switches.size() == truth.switches.size() ? 0 : INFINITY;
        for (std::size_t i = 0; std::isfinite(switch_gap) && i < ls.switches.size(); ++i)
          switch_gap = std::max(switch_gap, std::abs(ls.switches[i] - truth.switches[i]));
        const double sat_gap = std::abs(ls.saturated_time - truth.saturated_time);
        BOOST_TEST_MESSAGE(c.law << (kind == ActuatorLimits::Kind::box ? " box" : " norm") << ": "
                                 << truth.switches.size() << " switches, saturated " << truth.saturated_time
                                 << " s (oracle), " << ls.saturated_time << " s (loop); max |dphi| = " << d.angle
                                 << " rad, |domega| = " << d.rate << ", |d(s, omega0)| = " << d.states
                                 << ", switch times " << switch_gap << " s, saturated time " << sat_gap
                                 << " s; off axis " << d.off_axis << ", flag mismatches " << d.flag_mismatches
                                 << "; oracle self-check " << self);
        BOOST_TEST(d.off_axis == 0.0);  // measured 0: the body stays on the axis exactly
        BOOST_TEST(d.flag_mismatches == 0);
        // Measured on the event-located loop (closed_loop.cpp as rewritten to locate the switches):
        // angle 1.1e-12 rad (2.11), 4.4e-13 (5.7); rate 5.8e-13 rad/s, 1.4e-13; s, ω0 1.3e-12 (5.7);
        // switch times 3.4e-12 s, 2.7e-12; saturated time 4.3e-12 s, 2.7e-12. The loop that steps
        // over the switches (closed_loop.cpp at 1798d53) is off by 4.2e-8 rad (2.11), 7.7e-8 (5.7);
        // 1.8e-8, 1.6e-8 rad/s; s, ω0 8.7e-9; switch times 3.0e-7 s, 4.0e-7; saturated time
        // 3.6e-7 s, 4.5e-7: it fails every check below but the flags.
        BOOST_TEST(d.angle < 1e-11);
        BOOST_TEST(d.rate < 5e-12);
        BOOST_TEST(d.states < 1e-11);
        BOOST_TEST(switch_gap < 3e-11);
        BOOST_TEST(sat_gap < 4e-11);
      }
    // The oracle bites: the loop without the limit, and the clip 1e-6 looser, are far from it.
    LoopSetup free{law, c.gains, InertiaTensor(J)};
    const auto unlimited = simulate_closed_loop(free, rest, no_torque(),
                                                {axis_attitude(c.phi0), Eigen::Vector3d::Zero()}, c.t_end, 0.1);
    double free_gap = 0;
    for (std::size_t k = 0; k < unlimited.size(); ++k)
      free_gap = std::max(free_gap, std::abs(axis_angle(unlimited[k].lambda) - truth.x[k][0]));
    const AxisRun looser = ClippedAxis(torque, J(0, 0), c.U_max * (1 + 1e-6)).fly(x0, c.t_end, 0.1);
    double looser_gap = 0;
    for (std::size_t k = 0; k < truth.t.size(); ++k)
      looser_gap = std::max(looser_gap, std::abs(looser.x[k][0] - truth.x[k][0]));
    const double looser_time = std::abs(looser.saturated_time - truth.saturated_time);
    BOOST_TEST_MESSAGE(c.law << ": unlimited loop off by " << free_gap << " rad; U_max (1 + 1e-6) off by " << looser_gap
                             << " rad, saturated time by " << looser_time << " s");
    // Measured: 1.07 rad (2.11), 0.99 (5.7); 9.9e-7 rad and 8.1e-6 s (2.11), 1.4e-6 rad and 1.0e-5 s (5.7).
    BOOST_TEST(free_gap > 1e-2);
    BOOST_TEST(looser_gap > 1e-8);
    BOOST_TEST(looser_time > 1e-6);
  }
}

// The sampled loop with a box limit and a rate limit: at every control step, from the command of a
// twin OnboardController given the same samples (the loop's controller sees exactly these inputs),
//   U_i = clamp(clamp(c_i, −U_max, U_max), U_i(k−1) − R dt, U_i(k−1) + R dt)   (k > 0),
// hence |U_i| ≤ U_max, |ΔU_i| ≤ R dt, U = clip(c) where the rate limit is inactive, and the
// saturated flag is U ≠ c. Also |H(t_k) − H(0)| ≤ √3 U_max t_k.
BOOST_AUTO_TEST_CASE(sampled_box_and_rate_limits_are_their_definitions_at_every_step) {
  const Law law = Law::find("(5.7)-(5.12)");
  const Eigen::Matrix3d J = test::scenario_inertia();
  const RestProgram rest(kIdentity);
  const double U_max = 1.0, R = 0.5, dt = 0.01;
  LoopSetup setup{law, ScalarGains(1.0, 0.25), InertiaTensor(J)};
  setup.plant.actuator = ActuatorLimits{ActuatorLimits::Kind::box, U_max, R};
  const BodyState start = skew_slew_start();
  const auto samples = simulate_onboard(setup, rest, no_torque(), start, 60, dt);
  OnboardController twin(law, setup.gains, setup.inertia, start.lambda);
  int box_active = 0, rate_active = 0, free_steps = 0, violations = 0, flag_errors = 0;  // violations: |U_i| > U_max
  int tighter_rate = 0, tighter_box = 0;  // the same samples against 1 % tighter limits
  double worst_free = 0, worst_definition = 0, worst_step = 0;
  const Eigen::Vector3d H0 = inertial(start.lambda, J * start.omega_x);
  double momentum_ratio = 0;  // max over t > 0 of |H(t) − H(0)| / (√3 U_max t)
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const LoopSample& s = samples[k];
    const Eigen::Vector3d c = twin.update(dt, s.omega_x, rest.at(s.t), Eigen::Vector3d::Zero());
    Eigen::Vector3d clip = c;
    for (int i = 0; i < 3; ++i) clip[i] = std::clamp(c[i], -U_max, U_max);
    Eigen::Vector3d expected = clip;
    bool rate_limited = false;
    if (k > 0) {
      const Eigen::Vector3d& held = samples[k - 1].torque;
      for (int i = 0; i < 3; ++i) {
        expected[i] = std::clamp(clip[i], held[i] - R * dt, held[i] + R * dt);
        rate_limited = rate_limited || expected[i] != clip[i];
        const double step = std::abs(s.torque[i] - held[i]);
        worst_step = std::max(worst_step, step / (R * dt));
        tighter_rate += step > 0.99 * R * dt;
      }
    }
    for (int i = 0; i < 3; ++i) {
      violations += std::abs(s.torque[i]) > U_max;
      tighter_box += std::abs(s.torque[i]) > 0.99 * U_max;
    }
    box_active += clip != c;
    rate_active += rate_limited;
    worst_definition = std::max(worst_definition, (s.torque - expected).cwiseAbs().maxCoeff());
    if (!rate_limited) {
      ++free_steps;
      worst_free = std::max(worst_free, (s.torque - clip).cwiseAbs().maxCoeff());
    }
    flag_errors += s.saturated != (s.torque != c);
    if (s.t > 0)
      momentum_ratio =
          std::max(momentum_ratio, (inertial(s.lambda, J * s.omega_x) - H0).norm() / (std::sqrt(3.0) * U_max * s.t));
  }
  BOOST_TEST_MESSAGE("sampled, box " << U_max << " N m, rate " << R << " N m/s, dt " << dt << ": " << samples.size()
                                     << " steps, box active " << box_active << ", rate active " << rate_active
                                     << ", neither " << free_steps << "; max |U - clip(c)| where the rate limit is "
                                     << "inactive " << worst_free << ", max |U - definition| " << worst_definition
                                     << ", max |dU_i|/(R dt) - 1 " << worst_step - 1
                                     << ", 1 - max |dH|/(sqrt 3 U t) " << 1 - momentum_ratio
                                     << "; over 1 % tighter limits: rate " << tighter_rate << ", box " << tighter_box);
  // Measured: 0 and 0 (the loop's controller and the twin see the same inputs, the clamps are
  // exact); max |ΔU_i|/(R dt) − 1 = 8.9e-16 (the rounding of held ± R dt); 1 − max |ΔH|/(√3 U_max t)
  // = 2.9e-13 (the first step puts all three axes on the box).
  BOOST_TEST(violations == 0);
  BOOST_TEST(flag_errors == 0);
  BOOST_TEST(worst_free == 0.0);
  BOOST_TEST(worst_definition == 0.0);
  BOOST_TEST(worst_step <= 1 + 5e-15);
  BOOST_TEST(momentum_ratio <= 1 + 1e-15);
  // Not vacuous: each regime occurs, and the loop reaches both limits (a 1 % looser actuator fails).
  BOOST_TEST(box_active > 0);
  BOOST_TEST(rate_active > 0);
  BOOST_TEST(free_steps > 0);
  BOOST_TEST(tighter_rate > 0);
  BOOST_TEST(tighter_box > 0);
}

// An inertia error on one axis: the law forms U = J11 φ''_ref with the model's J11 and the plant has
// (1 + δ) J11, so φ'' = φ''_ref / (1 + δ). In y = sin(φ/2) (the (2.11) variable μ):
//   ÿ + p0 ẏ + q0 y = −δ/(1 + δ) · [−p0 ẏ − q0 y + y ẏ²/(1 − y²)],
// whose first order e = ∂y/∂δ obeys
//   e'' + p0 e' + q0 e = p0 ẏ_ref + q0 y_ref − y_ref ẏ_ref²/(1 − y_ref²),   e(0) = e'(0) = 0,
// along the exact transient y_ref. So μ − μ_exact = δ e + O(δ²): linear in δ.
BOOST_AUTO_TEST_CASE(model_error_on_one_axis_is_the_perturbed_reference_form) {
  const Law law = Law::find("(2.11)");
  const ScalarGains g(1.2, 0.8);
  const Eigen::Matrix3d J = diagonal(10, 14, 18);
  const RestProgram rest(kIdentity);
  const double phi0 = 1.5, w0 = 0.1, t_end = 30, out = 0.1;
  // The exact transient, underdamped (p0² = 1.44 < 4 q0 = 3.2), by formula.
  const double a = 0.5 * g.p0(), beta = std::sqrt(g.q0() - a * a);
  const double y0 = std::sin(0.5 * phi0), yd0 = 0.5 * w0 * std::cos(0.5 * phi0);
  const auto y_ref = [&](double t) {
    return std::exp(-a * t) * (y0 * std::cos(beta * t) + (yd0 + a * y0) / beta * std::sin(beta * t));
  };
  const auto yd_ref = [&](double t) {
    return std::exp(-a * t) * (yd0 * std::cos(beta * t) - (g.q0() * y0 + a * yd0) / beta * std::sin(beta * t));
  };
  // The sensitivity e(t) at the output times.
  std::vector<double> e{0.0};
  {
    std::array<double, 2> z{0, 0};
    const auto rhs = [&](const std::array<double, 2>& x, std::array<double, 2>& dx, double t) {
      const double y = y_ref(t), yd = yd_ref(t);
      dx = {x[1], -g.p0() * x[1] - g.q0() * x[0] + g.p0() * yd + g.q0() * y - y * yd * yd / (1 - y * y)};
    };
    auto stepper = odeint::make_controlled<odeint::runge_kutta_fehlberg78<std::array<double, 2>>>(1e-14, 1e-14);
    for (int k = 1; k <= static_cast<int>(t_end / out + 0.5); ++k) {
      odeint::integrate_adaptive(stepper, rhs, z, (k - 1) * out, k * out, 1e-3);
      e.push_back(z[0]);
    }
  }
  double e_max = 0;
  for (double v : e) e_max = std::max(e_max, std::abs(v));
  struct Figures {
    double trajectory = 0;  // max |φ_loop − φ_oracle|, |ω_loop − ω_oracle|
    double mu_error = 0;    // max |μ − μ_exact|
    double first_order = 0; // max |μ − μ_exact − δ e|
    double wrong_sign = 0;  // max |μ − μ_exact + δ e|: the first order of a plant with (1 − δ) J
  };
  const auto run = [&](double delta) {
    LoopSetup setup{law, g, InertiaTensor(J)};
    setup.plant.inertia = InertiaTensor((1 + delta) * J);
    const auto loop = simulate_closed_loop(setup, rest, no_torque(), {axis_attitude(phi0), Eigen::Vector3d(w0, 0, 0)},
                                           t_end, out);
    const AxisRun oracle = ClippedAxis(law_2_11_by_hand(J(0, 0), g), (1 + delta) * J(0, 0), INFINITY)
                               .fly({phi0, w0, 0, 0}, t_end, out);
    BOOST_TEST_REQUIRE(loop.size() == e.size());
    Figures f;
    for (std::size_t k = 0; k < loop.size(); ++k) {
      f.trajectory = std::max({f.trajectory, std::abs(axis_angle(loop[k].lambda) - oracle.x[k][0]),
                               std::abs(loop[k].omega_x[0] - oracle.x[k][1])});
      const double d = loop[k].mu[0] - y_ref(loop[k].t);
      f.mu_error = std::max(f.mu_error, std::abs(d));
      f.first_order = std::max(f.first_order, std::abs(d - delta * e[k]));
      f.wrong_sign = std::max(f.wrong_sign, std::abs(d + delta * e[k]));
    }
    return f;
  };
  const double delta = 0.02;
  const Figures f1 = run(delta), f2 = run(2 * delta), f0 = run(0);
  const double ratio = f2.mu_error / f1.mu_error;
  BOOST_TEST_MESSAGE("model error on one axis: delta " << delta << ": max |mu - mu_exact| = " << f1.mu_error
                                                       << ", 2 delta: " << f2.mu_error << " (ratio " << ratio
                                                       << "); first order delta max|e| = " << delta * e_max
                                                       << ", residual " << f1.first_order << " / " << f2.first_order
                                                       << " (ratio " << f2.first_order / f1.first_order
                                                       << "); loop vs scalar ODE " << f1.trajectory << ", "
                                                       << f2.trajectory << "; delta 0: " << f0.mu_error
                                                       << "; against the opposite sign " << f1.wrong_sign);
  // Measured: loop against the scalar ODE 5.0e-13 (event rewrite; 6.3e-14 at 1798d53, which steps
  // to each output); δ = 0 leaves 2.4e-13 (2.8e-14); max |μ − μ_exact| 2.809e-3 and 5.599e-3, ratio
  // 1.9934; against δ max|e| = 2.818e-3: 0.9969; residual of the first order 3.64e-5 = 0.013 of
  // max |μ − μ_exact|, and 1.447e-4 at 2δ (ratio 3.980: second order).
  BOOST_TEST(f1.trajectory < 5e-12);
  BOOST_TEST(f2.trajectory < 5e-12);
  BOOST_TEST(f0.mu_error < 2e-12);
  BOOST_TEST(std::abs(ratio - 2) < 0.05);
  BOOST_TEST(std::abs(f1.mu_error / (delta * e_max) - 1) < 0.03);
  BOOST_TEST(f1.first_order < 0.1 * f1.mu_error);
  BOOST_TEST(std::abs(f2.first_order / f1.first_order - 4) < 0.2);
  // The first order bites: the same figures against the opposite error (a plant given (1 − δ) J,
  // or the law given the plant's J and the plant the model's) miss by about 2 δ max|e| (measured
  // 5.6e-3), and a loop that ignored PlantTruth.inertia would leave the δ = 0 figure.
  BOOST_TEST(f1.wrong_sign > 1.5 * f1.mu_error);
}
