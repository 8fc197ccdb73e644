#pragma once
// What the two simulators (closed_loop.hpp: continuous law; onboard_loop.hpp: sampled
// OnboardController) share: the setup, the argument checks and the output sample. The true external
// torque (ExternalTorque) and the start (BodyState) are flight types, included from runtime/flight/.
#include "runtime/flight/body_state.hpp"
#include "runtime/flight/external_torque.hpp"
#include "runtime/flight/inertia_tensor.hpp"
#include "runtime/flight/law.hpp"
#include "runtime/flight/law_gains.hpp"
#include "runtime/flight/quaternion.hpp"
#include "runtime/flight/require.hpp"
#include "runtime/flight/scalar_gains.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace etalon {

struct LoopSetup {
  Law law;
  LawGains gains;
  InertiaTensor inertia;  // the body's; the law is given the same J
};

// Error-controlled integration (Boost.Odeint), per state component: abs_tol + rel_tol·|x|.
struct IntegrationTolerances {
  double abs_tol = 1e-12;
  double rel_tol = 1e-12;
};

// The checks both simulators make on their arguments; `step_name` names the output or control step.
inline void require_valid_run(const BodyState& initial, double t_end, double step,
                              const char* step_name, const IntegrationTolerances& tolerances) {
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
  Eigen::Vector3d torque;     // U_X applied at t
  Eigen::Vector4d mu;         // simulated variable of the law's form: Law::error(...).x (μ = N − 1 …)
  double norm_drift;          // | |λ| − 1 | of the integrator state before normalizing
};

}  // namespace etalon
