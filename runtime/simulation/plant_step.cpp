#include "etalon/runtime/simulation/plant_step.hpp"

#include "etalon/runtime/flight/require.hpp"
#include "etalon/runtime/simulation/odeint.hpp"
#include "etalon/runtime/simulation/rigid_body.hpp"

#include <algorithm>
#include <cmath>

namespace etalon {

namespace {

namespace odeint = boost::numeric::odeint;
using Fehlberg78 = odeint::runge_kutta_fehlberg78<PlantState>;
using Dopri5 = odeint::runge_kutta_dopri5<PlantState>;

// Halvings of a failing interval before the rest of it goes to the controlled stepper.
constexpr int max_depth = 12;

// The body under the held control torque and the true M_X(t, λ, ω_X).
struct Body {
  const InertiaTensor& inertia;
  const ExternalTorque& disturbance;
  const Eigen::Vector3d& torque;

  void operator()(const PlantState& x, PlantState& dxdt, double t) const {
    require_finite_state(x, t);  // LoopDivergence (loop_divergence.hpp)
    const Eigen::Quaterniond lambda(x[0], x[1], x[2], x[3]);
    const Eigen::Vector3d omega(x[4], x[5], x[6]);
    const Eigen::Vector3d M =
        require_finite(disturbance(t, lambda.normalized(), omega), "external torque M");
    const Eigen::Vector4d lambda_dot = attitude_rate(lambda, omega);            // (5.1)
    const Eigen::Vector3d omega_dot = angular_acceleration(inertia, omega, torque, M);
    for (int i = 0; i < 4; ++i) dxdt[i] = lambda_dot[i];
    for (int i = 0; i < 3; ++i) dxdt[4 + i] = omega_dot[i];
  }
};

bool within(const PlantState& err, const PlantState& from, const PlantState& to,
            const IntegrationTolerances& tol) {
  for (std::size_t i = 0; i < err.size(); ++i) {
    const double scale = tol.abs_tol + tol.rel_tol * std::max(std::abs(from[i]), std::abs(to[i]));
    if (!(std::abs(err[i]) <= scale)) return false;  // NaN fails too
  }
  return true;
}

// [t0, t1] by one embedded step, or by its two halves when it misses the tolerances. `rate` is
// ẋ(t0) under this torque when known (the previous piece's last stage: Dormand–Prince's FSAL
// property), and on return ẋ(t1) when the last piece was an embedded step.
int step(Dopri5& stepper, const Body& body, PlantState& x, double t0, double t1,
         const IntegrationTolerances& tol, int depth, PlantState& rate, bool& rate_known) {
  if (depth > max_depth) {
    odeint::controlled_runge_kutta<Fehlberg78> controlled{
        odeint::default_error_checker<double, odeint::array_algebra, odeint::default_operations>(
            tol.abs_tol, tol.rel_tol)};
    odeint::integrate_adaptive(controlled, body, x, t0, t1, t1 - t0);
    rate_known = false;
    return 1;
  }
  PlantState trial, err, dxdt_out;
  if (!rate_known) body(x, rate, t0);
  stepper.do_step(body, x, rate, t0, trial, dxdt_out, t1 - t0, err);
  if (within(err, x, trial, tol)) {
    x = trial;
    rate = dxdt_out;
    rate_known = true;
    return 1;
  }
  const double mid = t0 + 0.5 * (t1 - t0);
  rate_known = true;  // ẋ(t0) is still `rate`
  const int first = step(stepper, body, x, t0, mid, tol, depth + 1, rate, rate_known);
  return first + step(stepper, body, x, mid, t1, tol, depth + 1, rate, rate_known);
}

}  // namespace

int propagate_plant(const InertiaTensor& inertia, const ExternalTorque& disturbance,
                    const Eigen::Vector3d& torque, PlantState& x, double t0, double t1,
                    const IntegrationTolerances& tolerances, PlantRate* carried) {
  Dopri5 stepper;
  const Body body{inertia, disturbance, torque};
  PlantState rate{};
  bool known = false;
  // ẋ(t0) carried from the previous interval, taken under its torque: the same state and M, so
  // only ω̇_X changes, by J⁻¹ (U − U_previous) (Euler's equations are linear in U).
  if (carried && carried->known && carried->t == t0) {
    rate = carried->rate;
    const Eigen::Vector3d change = inertia.inverse() * (torque - carried->torque);
    for (int i = 0; i < 3; ++i) rate[4 + static_cast<std::size_t>(i)] += change[i];
    known = true;
  }
  const int pieces = step(stepper, body, x, t0, t1, tolerances, 0, rate, known);
  if (carried) *carried = PlantRate{known, t1, rate, torque};
  return pieces;
}

}  // namespace etalon
