#pragma once
// A loop whose right-hand side switches (an actuator limit on and off, a baseline's sign) integrated
// as a hybrid system: error-controlled Runge–Kutta–Fehlberg 7(8) steps on one branch, on which the
// right-hand side is smooth; after each accepted step the branch's switching margins are evaluated
// at its end, and where one has turned negative the earliest root is located on the step's
// extension (one fehlberg78 step from the step's start, TOMS 748 to the time's last bits), the step
// cut there and the branch changed. So the trajectory is the true solution to the tolerance, not
// one the integrator smoothed across the switches, and a switch time is an event of the run.
//
// System (the loop on its current branch):
//   void operator()(const State& x, State& dxdt, double t) const   the right-hand side
//   int surfaces() const                                            switching surfaces of the branch
//   double margin(const State& x, double t, int surface) const      ≥ 0 while the branch holds
//   void cross(const State& x, double t, int surface)               the branch beyond the surface
// on_piece(x0, t0, x1, t1) gets each piece on its branch, before the branch changes.
#include "etalon/runtime/simulation/loop_divergence.hpp"
#include "etalon/runtime/simulation/loop_interval.hpp"
#include "etalon/runtime/simulation/odeint.hpp"
#include "etalon/runtime/simulation/simulation.hpp"

#include <boost/math/tools/roots.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>

namespace etalon {

template <class State>
using HybridStepper = boost::numeric::odeint::runge_kutta_fehlberg78<State>;

// One piece [t0, t1] of a hybrid loop on its branch (loop_interval.hpp); its extension is one
// fehlberg78 step from t0. Loop: the right-hand side on its branch (operator()), its branch's
// `branch.saturated()` and `LoopSample sample(const State&, double t) const`.
template <class State, class Loop>
class HybridInterval final : public LoopInterval {
 public:
  HybridInterval(const Loop& loop, const State& x0, double t0, const LoopSample& start, const State& x1, double t1)
      : loop_(loop), x0_(x0), x1_(x1), t0_(t0), t1_(t1), start_(start), end_(loop.sample(x1, t1)) {}
  const LoopSample& start() const override { return start_; }
  const LoopSample& end() const override { return end_; }
  bool saturated() const override { return loop_.branch.saturated(); }
  LoopSample at(double t) const override {
    if (t <= t0_) return start_;
    if (t >= t1_) return end_;
    State x;
    HybridStepper<State>().do_step(loop_, x0_, t0_, x, t - t0_);
    return loop_.sample(x, t);
  }
  LoopSample along(bool from_end, double h) const override {
    const State& x = from_end ? x1_ : x0_;
    const double t = from_end ? t1_ : t0_;
    State dxdt, probe;
    loop_(x, dxdt, t);
    for (std::size_t i = 0; i < x.size(); ++i) probe[i] = x[i] + h * dxdt[i];
    return loop_.sample(probe, t + h);
  }

 private:
  const Loop& loop_;
  State x0_, x1_;
  double t0_, t1_;
  LoopSample start_, end_;
};

// The steps a run takes alone (no lockstep group, lockstep.hpp).
struct OwnSteps {
  template <class State>
  std::optional<boost::numeric::odeint::controlled_step_result> operator()(State&, double&, double&) const {
    return std::nullopt;
  }
};

// lockstep(x, t, dt) hands the error-controlled step the loop is about to try to its group and
// returns its result (x, t, dt updated as the stepper's try_step updates them), or nothing when the
// run is to take it itself.
template <class State, class System, class OnPiece, class Lockstep = OwnSteps>
void integrate_hybrid(System& system, State x, double t_end, const IntegrationTolerances& tolerances,
                      OnPiece&& on_piece, Lockstep&& lockstep = Lockstep{}) {
  namespace odeint = boost::numeric::odeint;
  using Stepper = odeint::controlled_runge_kutta<HybridStepper<State>>;
  Stepper stepper{odeint::default_error_checker<double, odeint::array_algebra, odeint::default_operations>(
      tolerances.abs_tol, tolerances.rel_tol)};
  HybridStepper<State> extension;
  double t = 0, dt = std::min(t_end, 1e-3);
  std::size_t rejected = 0;
  while (t < t_end) {
    const State x0 = x;
    const double t0 = t;
    if (t + dt > t_end || t_end - (t + dt) < 1e-12 * t_end) dt = t_end - t;
    const bool last = dt == t_end - t;
    odeint::controlled_step_result tried;
    try {
      const auto shared = lockstep(x, t, dt);
      tried = shared ? *shared : stepper.try_step(system, x, t, dt);
    } catch (const LoopDivergence& e) {
      // A trial stage beyond the finite numbers is the step overshooting a divergence (stages are
      // not in time order): shorter steps, until the divergence is the solution's own.
      x = x0, t = t0;
      if (dt > 1e-10 * std::max(1.0, std::abs(t))) {
        dt *= 0.25;
        continue;
      }
      // The shortest step cannot be taken: the divergence is at its end (a stage's own time can lie
      // before it).
      const std::string m = e.what(), at = ": " + e.state() + " ";
      const std::size_t k = m.find(at);
      throw LoopDivergence(e.state(), e.value(), t0 + dt, k == std::string::npos ? m : m.substr(k + at.size()));
    }
    if (tried == odeint::fail) {
      if (++rejected > 10000 || !(t + dt > t))
        throw LoopDivergence("step", dt, t, "= " + format_number(dt) + " s: the integrator cannot meet its tolerance");
      continue;
    }
    rejected = 0;
    // The earliest switch within the step, if any.
    double first = t;
    int surface = -1;
    for (int j = 0; j < system.surfaces(); ++j) {
      const double m1 = system.margin(x, t, j);
      if (!(m1 < 0)) continue;
      const double m0 = system.margin(x0, t0, j);
      if (!(m0 > 0)) continue;  // the step starts on the surface: no earlier root to find
      const double t1 = t;
      auto g = [&](double tau) {
        if (tau == t1) return m1;
        State xs;
        extension.do_step(system, x0, t0, xs, tau - t0);
        return system.margin(xs, tau, j);
      };
      std::uintmax_t iterations = 100;
      const auto r = boost::math::tools::toms748_solve(g, t0, t1, m0, m1,
                                                       boost::math::tools::eps_tolerance<double>(52), iterations);
      if (r.second < first) first = r.second, surface = j;  // r.second: the margin's negative side
    }
    bool cut = false;
    if (surface >= 0 && first < t) {
      extension.do_step(system, x0, t0, x, first - t0);
      t = first;
      cut = true;
    }
    if (last && !cut) t = t_end;  // t0 + (t_end − t0) can miss t_end by a rounding
    on_piece(x0, t0, static_cast<const State&>(x), t);
    if (surface >= 0) system.cross(x, t, surface);
  }
}

}  // namespace etalon
