#pragma once
// The sampled loop's plant over one control interval: the body of sec. 2 (kinematics (5.1),
// Euler's equations; rigid_body.hpp) under a control torque held over the interval and the true
// M_X(t, λ, ω_X). Declared apart from the loop so its accuracy can be checked on its own.
#include "etalon/runtime/flight/external_torque.hpp"
#include "etalon/runtime/flight/inertia_tensor.hpp"
#include "etalon/runtime/simulation/lockstep.hpp"
#include "etalon/runtime/simulation/simulation.hpp"

#include <Eigen/Core>

#include <array>

namespace etalon {

using PlantState = std::array<double, 7>;  // λ0..λ3 (scalar first, not renormalized), ω_X

// Advances x from t0 to t1 > t0 under the held `torque`. One embedded Dormand-Prince 5(4) step over
// the whole interval, kept (its 5th-order result) when the 4th-order error estimate is within
// abs_tol + rel_tol·max(|x_i(t0)|, |x_i(t1)|) for every component; a failing step is bisected, each
// half tried the same way, down to (t1 − t0)/2^12, below which that piece is left to Odeint's
// error-controlled fehlberg78 (the loop's integrator before). Returns the number of embedded steps
// kept (1 when the interval passed at once).
// Why one step: the torque is constant over the interval, so the right-hand side is smooth in it
// and a step-size controller restarted at every control step (what the loop did) spends most of
// its evaluations finding a step the interval's length already is. Why 5(4), not 7(8): 7 evaluations
// of the body (and of the caller's M model) against 13, and at 100 Hz for |ω_X| up to a few rad/s
// the estimate passes 1e-12 at once or after one or two bisections (tests/test_runtime_onboard_plant.cpp
// measures the kept result against a 1e-13 controlled fehlberg78: ≤ 1e-9 per interval).
// A state that leaves the finite numbers at any stage throws LoopDivergence naming it and the
// stage's time; a non-finite M throws std::invalid_argument ("external torque M").
// `carried` (optional) passes ẋ from one interval's end to the next interval's start, so the
// first stage is not evaluated again (Dormand–Prince is first-same-as-last): the caller keeps one
// PlantRate per run and passes it to every interval in order; it is used only when its time is t0.
struct PlantRate {
  bool known = false;
  double t = 0;
  PlantState rate{};
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();  // the torque `rate` was taken under
};
// With a seat (lockstep.hpp) each embedded step is taken by the run's group, to the same bits.
int propagate_plant(const InertiaTensor& inertia, const ExternalTorque& disturbance,
                    const Eigen::Vector3d& torque, PlantState& x, double t0, double t1,
                    const IntegrationTolerances& tolerances, PlantRate* carried = nullptr, StepSeat* seat = nullptr);

}  // namespace etalon
