#include "etalon/runtime/simulation/closed_loop.hpp"

#include "etalon/runtime/flight/batch_lanes.hpp"
#include "etalon/runtime/flight/kernel_lanes.hpp"
#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/flight/reference_form.hpp"
#include "etalon/runtime/flight/require.hpp"
#include "etalon/runtime/simulation/hybrid_integration.hpp"
#include "etalon/runtime/simulation/lockstep_step.hpp"
#include "etalon/runtime/simulation/loop_lanes.hpp"
#include "etalon/runtime/simulation/loop_interval.hpp"
#include "etalon/runtime/simulation/odeint.hpp"
#include "etalon/runtime/simulation/rigid_body.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

namespace etalon {

namespace {

namespace odeint = boost::numeric::odeint;
using State = std::array<double, 9>;  // λ0..λ3, ω_X, the law's states (s, ω0 or unused)

Eigen::Quaterniond raw_attitude(const State& x) { return {x[0], x[1], x[2], x[3]}; }
Eigen::Vector3d rate(const State& x) { return {x[4], x[5], x[6]}; }

// The law is evaluated at the normalized attitude: the exact flow keeps |λ| = 1, the integrator's
// drift is rounding-level (reported per sample as norm_drift), not a physical state. The actuators
// deliver the law's torque on one branch of their limits at a time (actuator.hpp): the right-hand
// side is smooth on a branch, and the loop changes branch only at a located switch.
struct ClosedLoop {
  const LoopSetup& setup;
  const ProgramMotion& program;
  const ExternalTorque& disturbance;
  ActuatorBranch branch{};

  struct Evaluation {
    Eigen::Quaterniond lambda;
    ProgramSample program;
    Eigen::Vector3d M;         // told to the law
    LawOutput law;
    Eigen::Vector3d delivered;  // the actuators' share of law.torque on the branch
    bool saturated;
    Eigen::Vector3d M_plant;    // M plus the torque the law is not told of
  };

  // LoopDivergence for a state that left the finite numbers, or at which the law cannot form a
  // finite output (loop_divergence.hpp).
  Evaluation evaluate(const State& x, double t) const {
    require_finite_state(x, t);
    const Eigen::Quaterniond lambda = raw_attitude(x).normalized();
    const Eigen::Vector3d omega = rate(x);
    const ProgramSample p = program.at(t);
    const Eigen::Vector3d M = require_finite(disturbance(t, lambda, omega), "external torque M");
    try {
      const LawOutput law =
          setup.law.evaluate(lambda, omega, p, LawStates(x[7], x[8]), setup.gains, setup.inertia, M);
      return with_output(lambda, p, M, law,
                         setup.plant.unmodelled
                             ? require_finite(setup.plant.unmodelled(t, lambda, omega), "unmodelled torque")
                             : Eigen::Vector3d::Zero());
    } catch (const std::invalid_argument&) {
      throw;
    } catch (const std::runtime_error& e) {
      throw LoopDivergence("torque", std::numeric_limits<double>::quiet_NaN(), t,
                           std::string("cannot be formed at omega_x = ") + format_vector(omega) +
                               ", s = " + format_number(x[7]) + ", omega0 = " + format_number(x[8]) +
                               " (" + e.what() + ")");
    }
  }

  // The evaluation at the law's output: the actuators' share on the branch, and the torque on the
  // plant (M and, when the run has one, the finite torque the law is not told of).
  Evaluation with_output(const Eigen::Quaterniond& lambda, const ProgramSample& p, const Eigen::Vector3d& M,
                         const LawOutput& law, const Eigen::Vector3d& unmodelled) const {
    Evaluation e{lambda, p, M, law, setup.plant.actuator.on_branch(law.torque, branch), branch.saturated(), M};
    if (setup.plant.unmodelled) e.M_plant += unmodelled;
    return e;
  }

  void operator()(const State& x, State& dxdt, double t) const { rates(x, evaluate(x, t), dxdt); }

  // ẋ at the evaluation e of x: (5.1), Euler's equations and the law's state rates.
  void rates(const State& x, const Evaluation& e, State& dxdt) const {
    const Eigen::Vector4d lambda_dot = attitude_rate(raw_attitude(x), rate(x));
    const Eigen::Vector3d omega_dot =
        angular_acceleration(setup.plant_inertia(), rate(x), e.delivered, e.M_plant);
    for (int i = 0; i < 4; ++i) dxdt[i] = lambda_dot[i];
    for (int i = 0; i < 3; ++i) dxdt[4 + i] = omega_dot[i];
    dxdt[7] = e.law.state_rate[0];   // zero for a law without states
    dxdt[8] = e.law.state_rate[1];
  }

  LoopSample sample(const State& x, double t) const;
};

using Fehlberg78 = odeint::runge_kutta_fehlberg78<State>;
// The start both entry points take: λ(0) on λ°(0)'s hemisphere, as the onboard controller does
// (onboard_controller.hpp), and the law's start states.
State start_state(const LoopSetup& setup, const ProgramMotion& program, const BodyState& initial) {
  const Eigen::Vector4d l0 =
      to_vector4(in_hemisphere_of(initial.lambda.normalized(), program.at(0.0).lambda));
  const LawStates z0 = setup.law.initial_states();
  return {l0[0], l0[1], l0[2], l0[3], initial.omega_x[0], initial.omega_x[1], initial.omega_x[2],
          z0[0], z0[1]};
}

// A rate-of-change limit acts between control steps: the continuous law has none.
void require_continuous_actuator(const ActuatorLimits& a) {
  if (a.limits_rate())
    throw std::invalid_argument("actuator max_rate (" + format_number(a.max_rate) +
                                " N m/s) acts between control steps: it needs the sampled controller");
}

// The checks of every entry point: the run's arguments, no rate limit, stable gains.
void require_valid_continuous_run(const LoopSetup& setup, const BodyState& initial, double t_end, double step,
                                  const char* step_name, const IntegrationTolerances& tolerances) {
  require_valid_run(initial, t_end, step, step_name, tolerances, setup.plant);
  require_continuous_actuator(setup.plant.actuator);
  require_stable_gains(setup.law, setup.gains);
}

LoopSample ClosedLoop::sample(const State& s, double t) const {
  const ClosedLoop::Evaluation e = evaluate(s, t);
  const LoopSample sample{t, e.lambda, rate(s), s[7], s[8], e.delivered,
                          setup.law.error(e.lambda, rate(s), e.program, LawStates(s[7], s[8]), setup.gains).x,
                          std::abs(raw_attitude(s).norm() - 1.0), e.saturated};
  require_finite_sample(sample);
  return sample;
}

// The loop's actuator branch as a hybrid system (hybrid_integration.hpp): surface j's margin is its
// switching function |U_j| − U_max (|U| − U_max) signed to be ≥ 0 while the branch holds.
struct HybridLoop {
  ClosedLoop& loop;
  bool crossed = false;
  void operator()(const State& x, State& dxdt, double t) const { loop(x, dxdt, t); }
  int surfaces() const { return loop.setup.plant.actuator.surfaces(); }
  double margin(const State& x, double t, int j) const {
    return loop.setup.plant.actuator.margin(loop.evaluate(x, t).law.torque, loop.branch, j);
  }
  void cross(const State& x, double t, int j) {
    loop.setup.plant.actuator.cross(loop.branch, loop.evaluate(x, t).law.torque, j);
    crossed = true;
  }
};

// The loop on its branch as hybrid_integration.hpp integrates it, and the run's start sample; every
// piece goes to `on_interval`, the first sample to `on_start`.
template <class OnStart, class OnInterval>
void fly_hybrid(ClosedLoop& loop, const State& x_start, double t_end, const IntegrationTolerances& tolerances,
                OnStart&& on_start, OnInterval&& on_interval, StepSeat* seat = nullptr);

}  // namespace

// A step of the continuous loop as its controlled stepper tries it (integrate_hybrid).
struct LoopStep final : LockstepStep {
  LoopStep(const ClosedLoop* l, const IntegrationTolerances* tol, const State& x0, double t0, double dt0)
      : LockstepStep(Kind::loop), loop(l), tolerances(tol), x(x0), t(t0), dt(dt0) {}
  const ClosedLoop* loop;
  const IntegrationTolerances* tolerances;
  State x;
  double t, dt;
  odeint::controlled_step_result result = odeint::fail;  // when taken
};

namespace {

// A group's pass: up to loop_lanes steps of one law, in columns (loop_lanes.hpp).
class LockstepPass {
 public:
  LockstepPass(LoopStep* const* steps, std::size_t n)
      : steps_(steps), n_(n), law_(steps[0]->loop->setup.law),
        lanes_(loop_lane_functions(widest_instruction_set())) {
    regular_ = law_.state_count() == 2;
    for (std::size_t l = 0; l < n; ++l) {
      const LoopStep& s = *steps[l];
      const LoopSetup& setup = s.loop->setup;
      // One kernel per pass, and the gains of its structure (else evaluate() names them).
      live_[l] = setup.law == law_ && setup.gains.structure() == law_.gain_structure();
      for (std::size_t i = 0; i < 9; ++i) x0_[i][l] = s.x[i];
      dt_[l] = s.dt;
      const std::array<double, 6> J = setup.inertia.packed();
      for (std::size_t i = 0; i < 6; ++i) J6_[i][l] = J[i];
      const InertiaTensor& plant = setup.plant_inertia();
      for (std::size_t i = 0; i < 9; ++i) Jp_[i][l] = plant.matrix().data()[i], Ji_[i][l] = plant.inverse().data()[i];
      for (int g = 0; g < law_.entry().gain_count; ++g) gains_[g][l] = setup.gains.packed()[g];
      margin_[l] = setup.law.singularity_margin();
    }
  }

  // controlled_runge_kutta<runge_kutta_fehlberg78>::try_step for every live lane: its stages, stage
  // sums (x + Σ (a_j·dt) k_j, left to right, as generic_rk_algorithm forms them), error checker
  // and step adjuster. A lane whose stage a check would not surely pass is left to its run.
  void take() {
    using Stepper = odeint::runge_kutta_fehlberg78<State>;
    static const odeint::rk78_coefficients_a1<double> a1;
    static const odeint::rk78_coefficients_a2<double> a2;
    static const odeint::rk78_coefficients_a3<double> a3;
    static const odeint::rk78_coefficients_a4<double> a4;
    static const odeint::rk78_coefficients_a5<double> a5;
    static const odeint::rk78_coefficients_a6<double> a6;
    static const odeint::rk78_coefficients_a7<double> a7;
    static const odeint::rk78_coefficients_a8<double> a8;
    static const odeint::rk78_coefficients_a9<double> a9;
    static const odeint::rk78_coefficients_a10<double> a10;
    static const odeint::rk78_coefficients_a11<double> a11;
    static const odeint::rk78_coefficients_a12<double> a12;
    static const odeint::rk78_coefficients_b<double> b;
    static const odeint::rk78_coefficients_db<double> db;
    static const odeint::rk78_coefficients_c<double> c;
    static const double* const a[12] = {a1.data(), a2.data(), a3.data(), a4.data(), a5.data(),  a6.data(),
                                        a7.data(), a8.data(), a9.data(), a10.data(), a11.data(), a12.data()};
    const double (*k[13])[loop_lanes];
    for (std::size_t j = 0; j < 13; ++j) k[j] = k_[j];
    for (std::size_t l = 0; l < n_; ++l) ts_[l] = steps_[l]->t;
    rates(x0_, k_[0]);
    // Stage j: k_j at x + Σ_{m<j} (a_j[m]·dt) k_m, time t + c[j]·dt.
    for (std::size_t j = 1; j <= 12; ++j) {
      lanes_.combine(n_, x0_, dt_, a[j - 1], j, k, xs_);
      for (std::size_t l = 0; l < n_; ++l) ts_[l] = steps_[l]->t + c[j] * steps_[l]->dt;
      rates(xs_, k_[j]);
    }
    lanes_.combine(n_, x0_, dt_, b.data(), 13, k, xs_);
    lanes_.combine(n_, nullptr, dt_, db.data(), 13, k, err_);
    const odeint::default_step_adjuster<double, double> adjuster;
    odeint::array_algebra algebra;
    for (std::size_t l = 0; l < n_; ++l) {
      LoopStep& s = *steps_[l];
      s.taken = live_[l];
      if (!live_[l]) continue;
      State out, err, rate0;
      for (std::size_t i = 0; i < 9; ++i) out[i] = xs_[i][l], err[i] = err_[i][l], rate0[i] = k_[0][i][l];
      const odeint::default_error_checker<double, odeint::array_algebra, odeint::default_operations> checker(
          s.tolerances->abs_tol, s.tolerances->rel_tol);
      const double max_rel_err = checker.error(algebra, s.x, rate0, err, s.dt);
      if (max_rel_err > 1.0) {
        s.dt = adjuster.decrease_step(s.dt, max_rel_err, Stepper::error_order_value);
        s.result = odeint::fail;
      } else {
        s.t += s.dt;
        s.dt = adjuster.increase_step(s.dt, max_rel_err, Stepper::stepper_order_value);
        s.x = out;
        s.result = odeint::success;
      }
    }
  }

 private:
  // ClosedLoop's right-hand side at (x, ts_) of the live lanes into xdot: the arithmetic over the
  // lanes, the program, M and the actuators' branch per lane as evaluate() takes them.
  void rates(const LaneState& x, LaneState& xdot) {
    for_live_lanes(lanes_, n_, x, lambda_, live_, [&](std::size_t l, const Eigen::Quaterniond& lambda,
                                                       const Eigen::Vector3d& omega) {
      const ClosedLoop& loop = *steps_[l]->loop;
      const ProgramSample p = loop.program.at(ts_[l]);
      const Eigen::Vector3d M = loop.disturbance(ts_[l], lambda, omega);
      Eigen::Vector3d M_plant = M;
      if (loop.setup.plant.unmodelled) {
        const Eigen::Vector3d u = loop.setup.plant.unmodelled(ts_[l], lambda, omega);
        if (!u.allFinite()) return false;
        M_plant += u;
      }
      const double program[10] = {p.lambda.w(), p.lambda.x(), p.lambda.y(), p.lambda.z(), p.omega_z[0],
                                  p.omega_z[1],  p.omega_z[2],  p.eps_z[0],   p.eps_z[1],   p.eps_z[2]};
      for (std::size_t i = 0; i < 10; ++i) program_[i][l] = program[i];
      for (std::size_t i = 0; i < 3; ++i)
        M_[i][l] = M[static_cast<Eigen::Index>(i)], M_plant_[i][l] = M_plant[static_cast<Eigen::Index>(i)];
      return true;  // M's finiteness is among the front end's checks
    });
    // Law's surely_unit: half the tolerance, the rest covers rounding.
    const LaneFront front{x,       lambda_, program_, M_, J6_, margin_, 0.5 * unit_quaternion_tolerance,
                          regular_, law_.singular_at_180()};
    lanes_.inputs(n_, front, in_, ok_);
    for (std::size_t l = 0; l < n_; ++l)
      if (ok_[l] == 0) live_[l] = false;
    LawColumns columns{};
    for (std::size_t f = 0; f < 26; ++f) columns.in[f] = in_[f];
    for (int g = 0; g < generated::max_gains; ++g) columns.gains[g] = gains_[g];
    for (int z = 0; z < generated::max_states; ++z) columns.states[z] = x[7 + z];
    OutputColumns outputs{};
    for (std::size_t f = 0; f < 8; ++f) outputs.out[f] = out_[f];
    law_kernel_columns(law_, n_, columns, outputs);
    // The actuators' share on each lane's branch; without a torque limit, the torque itself.
    bool limited = false;
    for (std::size_t l = 0; l < n_; ++l) limited |= steps_[l]->loop->setup.plant.actuator.limits_torque();
    for (std::size_t l = 0; limited && l < n_; ++l) {
      const ClosedLoop& loop = *steps_[l]->loop;
      const Eigen::Vector3d U(out_[3][l], out_[4][l], out_[5][l]);
      const Eigen::Vector3d delivered = loop.setup.plant.actuator.on_branch(U, loop.branch);
      for (std::size_t i = 0; i < 3; ++i) torque_[i][l] = delivered[static_cast<Eigen::Index>(i)];
    }
    const LaneBack back{x, out_, limited ? torque_ : out_ + 3, M_plant_, Jp_, Ji_, regular_};
    lanes_.rates(n_, back, xdot, ok_);
    for (std::size_t l = 0; l < n_; ++l)
      if (ok_[l] == 0) live_[l] = false;  // evaluate() names the non-finite output
  }

  LoopStep* const* steps_;
  std::size_t n_;
  const Law& law_;
  const LoopLaneFunctions& lanes_;
  bool regular_ = false;
  bool live_[loop_lanes] = {};
  // The inputs' columns zero first: the lanes past n_ of a register compute on zeros and are not
  // read. The stages' columns are written whole (to the register) before they are read.
  double x0_[9][loop_lanes] = {}, xs_[9][loop_lanes], err_[9][loop_lanes], k_[13][9][loop_lanes];
  double dt_[loop_lanes] = {}, ts_[loop_lanes] = {}, ok_[loop_lanes] = {},
         margin_[loop_lanes] = {};
  double lambda_[4][loop_lanes] = {}, program_[10][loop_lanes] = {}, M_[3][loop_lanes] = {},
         M_plant_[3][loop_lanes] = {}, J6_[6][loop_lanes] = {}, Jp_[9][loop_lanes] = {}, Ji_[9][loop_lanes] = {},
         gains_[generated::max_gains][loop_lanes] = {}, in_[26][loop_lanes] = {}, out_[8][loop_lanes] = {},
         torque_[3][loop_lanes] = {};
};

template <class OnStart, class OnInterval>
void fly_hybrid(ClosedLoop& loop, const State& x_start, double t_end, const IntegrationTolerances& tolerances,
                OnStart&& on_start, OnInterval&& on_interval, StepSeat* seat) {
  const ActuatorLimits& actuator = loop.setup.plant.actuator;
  if (actuator.surfaces() > 0) loop.branch = actuator.branch_of(loop.evaluate(x_start, 0.0).law.torque);
  LoopSample start = loop.sample(x_start, 0.0);
  on_start(start);
  HybridLoop hybrid{loop};
  integrate_hybrid(hybrid, x_start, t_end, tolerances, [&](const State& x0, double t0, const State& x1, double t1) {
    if (hybrid.crossed) start = loop.sample(x0, t0), hybrid.crossed = false;  // on the new branch
    const HybridInterval<State, ClosedLoop> piece(loop, x0, t0, start, x1, t1);
    on_interval(piece);
    start = piece.end();
  }, [&](State& x, double& t, double& dt) -> std::optional<odeint::controlled_step_result> {
    if (!seat) return std::nullopt;
    LoopStep step(&loop, &tolerances, x, t, dt);
    seat->await(step);
    if (!step.taken) return std::nullopt;
    x = step.x, t = step.t, dt = step.dt;
    return step.result;
  });
}

}  // namespace

void take_loop_steps(LockstepStep* const* steps, std::size_t n) {
  LoopStep* loop[loop_lanes];
  for (std::size_t i = 0; i < n; ++i) loop[i] = static_cast<LoopStep*>(steps[i]);  // Kind::loop
  LockstepPass(loop, n).take();
}

std::vector<LoopSample> simulate_closed_loop(const LoopSetup& setup, const ProgramMotion& program,
                                             const ExternalTorque& disturbance,
                                             const BodyState& initial, double t_end,
                                             double output_interval,
                                             const IntegrationTolerances& tolerances) {
  require_valid_continuous_run(setup, initial, t_end, output_interval, "output_interval", tolerances);

  OutputGrid grid(output_interval, t_end);
  std::vector<LoopSample> samples;
  samples.reserve(grid.rows());
  // The output times lie on the run's own solution: evaluated on the extension of the piece that
  // holds them, so the solution does not depend on output_interval.
  fly_closed_loop_intervals(setup, program, disturbance, initial, t_end,
                            [&](const LoopInterval& piece) {
                              grid(piece, [&samples](const LoopSample& row) { samples.push_back(row); });
                            },
                            tolerances);
  return samples;
}

void fly_closed_loop_intervals(const LoopSetup& setup, const ProgramMotion& program,
                               const ExternalTorque& disturbance, const BodyState& initial, double t_end,
                               const IntervalObserver& observe, const IntegrationTolerances& tolerances,
                               StepSeat* seat) {
  require_valid_continuous_run(setup, initial, t_end, t_end, "t_end", tolerances);
  ClosedLoop loop{setup, program, disturbance};
  fly_hybrid(loop, start_state(setup, program, initial), t_end, tolerances, [](const LoopSample&) {}, observe, seat);
}

void fly_closed_loop(const LoopSetup& setup, const ProgramMotion& program,
                     const ExternalTorque& disturbance, const BodyState& initial, double t_end,
                     const SampleObserver& observe, const IntegrationTolerances& tolerances) {
  require_valid_continuous_run(setup, initial, t_end, t_end, "t_end", tolerances);
  ClosedLoop loop{setup, program, disturbance};
  fly_hybrid(loop, start_state(setup, program, initial), t_end, tolerances, observe,
             [&](const LoopInterval& piece) { observe(piece.end()); });
}

}  // namespace etalon
