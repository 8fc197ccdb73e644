#include "etalon/runtime/simulation/plant_step.hpp"

#include "etalon/runtime/flight/kernel_lanes.hpp"
#include "etalon/runtime/flight/require.hpp"
#include "etalon/runtime/simulation/lockstep_step.hpp"
#include "etalon/runtime/simulation/loop_lanes.hpp"
#include "etalon/runtime/simulation/odeint.hpp"
#include "etalon/runtime/simulation/rigid_body.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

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

// One embedded Dormand–Prince step of one run's plant, for its lockstep group.
struct PlantStep final : LockstepStep {
  PlantStep(const Body& b, const PlantState& x0, const PlantState& rate0, double t0, double h)
      : LockstepStep(Kind::plant), body(&b), x(x0), dxdt_in(rate0), t(t0), dt(h) {}
  const Body* body;
  PlantState x, dxdt_in;
  double t, dt;
  PlantState out{}, dxdt_out{}, err{};  // when taken
};

// Odeint's runge_kutta_dopri5 do_step with its error (runge_kutta_dopri5.hpp): the same
// coefficients, stage sums 1·x + Σ (dt·b) k left to right, stage times t + dt·a.
struct Dopri5Tableau {
  double a[5] = {1.0 / 5, 3.0 / 10, 4.0 / 5, 8.0 / 9, 1.0};  // the stages' times; k6 at t + dt
  double b[5][5] = {{1.0 / 5},
                    {3.0 / 40, 9.0 / 40},
                    {44.0 / 45, -56.0 / 15, 32.0 / 9},
                    {19372.0 / 6561, -25360.0 / 2187, 64448.0 / 6561, -212.0 / 729},
                    {9017.0 / 3168, -355.0 / 33, 46732.0 / 5247, 49.0 / 176, -5103.0 / 18656}};
  double c[5] = {35.0 / 384, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84};  // on k1, k3, k4, k5, k6
  double dc[6] = {c[0] - 5179.0 / 57600, c[1] - 7571.0 / 16695, c[2] - 393.0 / 640, c[3] - -92097.0 / 339200,
                  c[4] - 187.0 / 2100, -1.0 / 40};  // on k1, k3, k4, k5, k6, ẋ(t + dt)
};

// Up to loop_lanes plant steps at once (loop_lanes.hpp); a lane at whose stage Body would throw is
// left to its run.
class PlantPass {
 public:
  PlantPass(PlantStep* const* steps, std::size_t n) : steps_(steps), n_(n), lanes_(loop_lane_functions(widest_instruction_set())) {
    for (auto& column : k_[0])
      for (double& v : column) v = 0;
    for (std::size_t l = 0; l < n; ++l) {
      const PlantStep& s = *steps[l];
      live_[l] = true;
      for (std::size_t i = 0; i < 7; ++i) x0_[i][l] = s.x[i], k_[0][i][l] = s.dxdt_in[i];
      dt_[l] = s.dt;
      for (std::size_t i = 0; i < 3; ++i) torque_[i][l] = s.body->torque[static_cast<Eigen::Index>(i)];
      for (std::size_t i = 0; i < 9; ++i)
        J_[i][l] = s.body->inertia.matrix().data()[i], Ji_[i][l] = s.body->inertia.inverse().data()[i];
    }
  }

  void take() {
    static const Dopri5Tableau tableau;
    const double (*k[7])[loop_lanes];
    for (std::size_t j = 0; j < 7; ++j) k[j] = k_[j];
    for (std::size_t j = 0; j < 5; ++j) {  // k_{j+1} at x + Σ_{m≤j} (dt·b_jm) k_m
      lanes_.combine(n_, x0_, dt_, tableau.b[j], j + 1, k, xs_);
      for (std::size_t l = 0; l < n_; ++l) ts_[l] = steps_[l]->t + steps_[l]->dt * tableau.a[j];
      rates(xs_, k_[j + 1]);
    }
    const double (*ends[6])[loop_lanes] = {k_[0], k_[2], k_[3], k_[4], k_[5], k_[6]};
    lanes_.combine(n_, x0_, dt_, tableau.c, 5, ends, out_);
    for (std::size_t l = 0; l < n_; ++l) ts_[l] = steps_[l]->t + steps_[l]->dt;
    rates(out_, k_[6]);  // ẋ at the step's end
    lanes_.combine(n_, nullptr, dt_, tableau.dc, 6, ends, err_);
    for (std::size_t l = 0; l < n_; ++l) {
      PlantStep& s = *steps_[l];
      s.taken = live_[l];
      if (!live_[l]) continue;
      for (std::size_t i = 0; i < 7; ++i) s.out[i] = out_[i][l], s.dxdt_out[i] = k_[6][i][l], s.err[i] = err_[i][l];
    }
  }

 private:
  // Body at (x, ts_) of the live lanes into xdot: M per lane at the normalized attitude, as Body
  // takes it; the rest over the lanes.
  void rates(const LaneState& x, LaneState& xdot) {
    for_live_lanes(lanes_, n_, x, lambda_, live_, [&](std::size_t l, const Eigen::Quaterniond& lambda,
                                                       const Eigen::Vector3d& omega) {
      const Eigen::Vector3d M = steps_[l]->body->disturbance(ts_[l], lambda, omega);
      for (std::size_t i = 0; i < 3; ++i) M_[i][l] = M[static_cast<Eigen::Index>(i)];
      return M.allFinite();  // Body refuses a non-finite M
    });
    const LaneBack back{x, none_, torque_, M_, J_, Ji_, false};
    lanes_.rates(n_, back, xdot, ok_);
  }

  PlantStep* const* steps_;
  std::size_t n_;
  const LoopLaneFunctions& lanes_;
  bool live_[loop_lanes] = {};
  // The inputs' columns zero first (the lanes past n_ of a register compute on zeros, unread; the
  // law's state columns 7, 8 stay 0: the plant has none); the stages' are written whole (to the
  // register) before they are read.
  double x0_[9][loop_lanes] = {}, xs_[9][loop_lanes], out_[9][loop_lanes], err_[9][loop_lanes], k_[7][9][loop_lanes];
  double dt_[loop_lanes] = {}, ts_[loop_lanes] = {}, ok_[loop_lanes] = {};
  double lambda_[4][loop_lanes] = {}, M_[3][loop_lanes] = {}, torque_[3][loop_lanes] = {}, J_[9][loop_lanes] = {},
         Ji_[9][loop_lanes] = {}, none_[8][loop_lanes] = {};  // no law output: the plant's torque is held
};

// [t0, t1] by one embedded step, or by its two halves when it misses the tolerances. `rate` is
// ẋ(t0) under this torque when known (the previous piece's last stage: Dormand–Prince's FSAL
// property), and on return ẋ(t1) when the last piece was an embedded step.
int step(Dopri5& stepper, const Body& body, PlantState& x, double t0, double t1,
         const IntegrationTolerances& tol, int depth, PlantState& rate, bool& rate_known, StepSeat* seat) {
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
  bool taken = false;
  if (seat) {
    PlantStep shared(body, x, rate, t0, t1 - t0);
    seat->await(shared);
    if ((taken = shared.taken)) trial = shared.out, dxdt_out = shared.dxdt_out, err = shared.err;
  }
  if (!taken) stepper.do_step(body, x, rate, t0, trial, dxdt_out, t1 - t0, err);
  if (within(err, x, trial, tol)) {
    x = trial;
    rate = dxdt_out;
    rate_known = true;
    return 1;
  }
  const double mid = t0 + 0.5 * (t1 - t0);
  rate_known = true;  // ẋ(t0) is still `rate`
  const int first = step(stepper, body, x, t0, mid, tol, depth + 1, rate, rate_known, seat);
  return first + step(stepper, body, x, mid, t1, tol, depth + 1, rate, rate_known, seat);
}

}  // namespace

void take_plant_steps(LockstepStep* const* steps, std::size_t n) {
  PlantStep* plant[loop_lanes];
  for (std::size_t i = 0; i < n; ++i) plant[i] = static_cast<PlantStep*>(steps[i]);  // Kind::plant
  PlantPass(plant, n).take();
}

int propagate_plant(const InertiaTensor& inertia, const ExternalTorque& disturbance,
                    const Eigen::Vector3d& torque, PlantState& x, double t0, double t1,
                    const IntegrationTolerances& tolerances, PlantRate* carried, StepSeat* seat) {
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
  const int pieces = step(stepper, body, x, t0, t1, tolerances, 0, rate, known, seat);
  if (carried) *carried = PlantRate{known, t1, rate, torque};
  return pieces;
}

}  // namespace etalon
