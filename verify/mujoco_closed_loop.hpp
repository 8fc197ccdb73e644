#pragma once
// The generated law closing the loop on MuJoCo's rigid-body dynamics, beside Simbody's
// (simbody_closed_loop.hpp): the same configuration, samples and counts (closed_loop.hpp), a second
// engine with another formulation (generalized coordinates of a free joint, a fixed-step RK4, its
// own quaternion integration and inertia compiler).
//
// The body is mujoco_model.hpp's. MuJoCo calls the control callback at every RK4 stage, after the
// position and velocity stages: it reads λ = qpos[3..6] (scalar first), ω_X = qvel[3..5] (body
// axes), s and ω0 from the two activations and the time, evaluates the law with the modelled M_X,
// writes U_X + M_X (+ the unmodelled torque) to qfrc_applied[3..5] (body axes) and keeps (ṡ, ω̇0)
// for the activation-dynamics callback, so the four stages see the law at their own states.
//
// The callbacks are MuJoCo's process-wide mjcb_control and mjcb_act_dyn, installed on first use;
// they act only on a thread running this loop (thread_local) and hand any other call to the
// callback installed before them. Replacing them afterwards makes the next run refuse to start
// (std::runtime_error). Warnings during a run go to the run (never to MUJOCO_LOG.TXT or stdout).
#include "verify/closed_loop.hpp"

#include <string>

namespace etalon {

// Builds the MuJoCo model for `config` and steps it from t = 0 to duration: each output interval in
// equal RK4 steps of at most config.timestep (so every output time is stepped to), the observer
// called after every step (at_output at the interval ends). Throws std::invalid_argument for a bad
// configuration (require_valid_closed_loop, an inertia MuJoCo refuses), the law's refusals as it
// throws them, and std::runtime_error naming the state when MuJoCo's state leaves the finite numbers
// (its bad-qpos, -qvel or -qacc warnings, or a non-finite activation).
ClosedLoopStats run_mujoco_closed_loop(const ClosedLoopConfig& config, const ClosedLoopObserver& observer);

// "RK4, h = 0.001 s": the integration run_mujoco_closed_loop makes of `config`.
std::string mujoco_integration(const ClosedLoopConfig& config);

}  // namespace etalon
