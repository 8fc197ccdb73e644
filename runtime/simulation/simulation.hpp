#pragma once
// What the two simulators (closed_loop.hpp: continuous law; onboard_loop.hpp: sampled
// OnboardController) share: the setup, the argument checks and the output sample. The true external
// torque (ExternalTorque) and the start (BodyState) are flight types, included from runtime/flight/.
#include "etalon/runtime/flight/body_state.hpp"
#include "etalon/runtime/flight/external_torque.hpp"
#include "etalon/runtime/flight/inertia_tensor.hpp"
#include "etalon/runtime/flight/law.hpp"
#include "etalon/runtime/flight/law_gains.hpp"
#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/flight/require.hpp"
#include "etalon/runtime/flight/scalar_gains.hpp"
#include "etalon/runtime/simulation/actuator.hpp"
#include "etalon/runtime/simulation/loop_divergence.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <optional>
#include <string>

namespace etalon {

// Where the plant differs from what the law is told: its own inertia tensor, a torque on the body
// the law does not compensate, the actuators' limits. The default is the law's own model.
struct PlantTruth {
  std::optional<InertiaTensor> inertia;  // the plant's J; empty: the law's
  ExternalTorque unmodelled;             // added to M_X on the body only; empty: none
  ActuatorLimits actuator;
};

// The torque the sampled loop (onboard_loop.hpp) holds over [t_k, t_k + dt): the one formed at the
// sample t_k (OnboardController::update, the default), or the one formed at the predicted middle of
// the interval from the program at t_k + dt/2 (the held-interval overload: second order also on a
// moving program). The continuous loop ignores it.
enum class SampledTorque { at_sample, mid_interval };

struct LoopSetup {
  Law law;
  LawGains gains;
  InertiaTensor inertia;  // the law's J (and the plant's unless plant.inertia is set)
  PlantTruth plant{};
  SampledTorque torque_form = SampledTorque::at_sample;

  const InertiaTensor& plant_inertia() const noexcept { return plant.inertia ? *plant.inertia : inertia; }
};

// Error-controlled integration (Boost.Odeint), per state component: abs_tol + rel_tol·|x|.
struct IntegrationTolerances {
  double abs_tol = 1e-12;
  double rel_tol = 1e-12;
};

// The checks both simulators make on their arguments; `step_name` names the output or control step.
inline void require_valid_run(const BodyState& initial, double t_end, double step,
                              const char* step_name, const IntegrationTolerances& tolerances,
                              const PlantTruth& plant = {}) {
  require_valid(plant.actuator);
  require_unit(initial.lambda, "initial lambda");
  require_finite(initial.omega_x, "initial omega_x");
  require_positive(t_end, "t_end");
  require_positive(step, step_name);
  require_positive(tolerances.abs_tol, "abs_tol");
  require_positive(tolerances.rel_tol, "rel_tol");
}

struct LoopSample {
  double t;
  Eigen::Quaterniond lambda;  // body attitude (normalized integrator state)
  Eigen::Vector3d omega_x;    // body rate
  double s;                   // controller state s (regular laws; 0 otherwise)
  double omega0;              // controller state ω0 (regular laws; 0 otherwise)
  Eigen::Vector3d torque;     // U_X applied at t: the delivered torque (actuator.hpp)
  Eigen::Vector4d mu;         // simulated variable of the law's form: Law::error(...).x (μ = N − 1 …)
  double norm_drift;          // | |λ| − 1 | of the integrator state before normalizing
  bool saturated = false;     // the actuators delivered less than the law commanded
  int sign = 0;               // a baseline's switching sign (baseline_loop.hpp); 0 for the paper's laws
};

// What a loop hands its caller at each sample it forms (the fly_* functions): the continuous loop at
// every accepted integrator step, the sampled loop at every control step. A campaign reduces them to
// its per-run figures without storing the run; simulate_* store them.
using SampleObserver = std::function<void(const LoopSample&)>;

// The rate the onboard controller is given at t for the body's true ω_X(t) (a gyro model: bias,
// noise). Called once per control step, in time order.
using RateSensor = std::function<Eigen::Vector3d(double t, const Eigen::Vector3d& omega_x)>;

// Attitude fixes the sampled controller folds in without restarting s, ω0
// (OnboardController::apply_attitude_fix): every `every` control steps (after the step's update) a
// measurement of the body's attitude, measure(t, λ_true), with fix gain `fix_gain`; with
// bias_gain > 0 the controller also estimates the gyro bias from them (enable_bias_estimate).
struct AttitudeFixes {
  std::size_t every = 0;  // 0: none
  std::function<Eigen::Quaterniond(double t, const Eigen::Quaterniond& truth)> measure;
  double fix_gain = 1;
  double bias_gain = 0;
};

// LoopDivergence (loop_divergence.hpp) for a part of a sample or state whose entries' squares do
// not sum to a finite double; the value named is its first non-finite entry, else its largest.
template <class V>
void require_finite_part(const V& v, const char* name, double t) {
  if (v.squaredNorm() <= std::numeric_limits<double>::max()) return;
  double worst = 0;
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (!std::isfinite(v[i])) {
      worst = v[i];
      break;
    }
    if (std::abs(v[i]) > std::abs(worst)) worst = v[i];
  }
  throw LoopDivergence(name, worst, t,
                       "= " + format_vector(Eigen::VectorXd(v)) +
                           (std::isfinite(worst) ? " is beyond the range a run can square (|x| > 1e154)"
                                                 : " is not finite"));
}

// Every part of a sample: λ, ω_X, (s, ω0), U_X, μ. Once per sample.
inline void require_finite_sample(const LoopSample& x) {
  // One sum of squares for the usual finite sample (each part's is at most it); the parts only for
  // one that fails.
  const double sum = x.lambda.coeffs().squaredNorm() + x.omega_x.squaredNorm() + x.s * x.s + x.omega0 * x.omega0 +
                     x.torque.squaredNorm() + x.mu.squaredNorm();
  if (sum <= std::numeric_limits<double>::max()) return;
  require_finite_part(x.lambda.coeffs(), "lambda", x.t);
  require_finite_part(x.omega_x, "omega_x", x.t);
  require_finite_part(Eigen::Matrix<double, 1, 1>(x.s), "s", x.t);
  require_finite_part(Eigen::Matrix<double, 1, 1>(x.omega0), "omega0", x.t);
  require_finite_part(x.torque, "torque", x.t);
  require_finite_part(x.mu, "mu", x.t);
}

// An integrator state λ0..λ3, ω_X (then s, ω0 in the continuous loop) at time t, with one sum of
// squares when it is fine.
template <std::size_t N>
void require_finite_state(const std::array<double, N>& x, double t) {
  const Eigen::Map<const Eigen::Matrix<double, N, 1>> v(x.data());
  if (v.squaredNorm() <= std::numeric_limits<double>::max()) return;
  require_finite_part(v.template head<4>(), "lambda", t);
  require_finite_part(v.template segment<3>(4), "omega_x", t);
  if constexpr (N > 7) {
    require_finite_part(v.template segment<1>(7), "s", t);
    require_finite_part(v.template segment<1>(8), "omega0", t);
  }
}

}  // namespace etalon
