#pragma once
// A law of the catalogue (or any torque law) closed on a rigid-body engine: what is flown, what each
// step reports, and the counts of the run. The engines, Simbody (simbody_closed_loop.hpp) and MuJoCo
// (mujoco_closed_loop.hpp), take this one configuration, report these samples and say nothing of
// their own types here.
#include "etalon/runtime/flight/external_torque.hpp"
#include "etalon/runtime/flight/law.hpp"
#include "etalon/runtime/flight/law_gains.hpp"
#include "etalon/runtime/flight/program_motion.hpp"
#include "etalon/runtime/flight/scalar_gains.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <functional>
#include <memory>
#include <optional>
#include <string>

namespace etalon {

enum class SimbodyIntegrator { runge_kutta_merson, runge_kutta_feldberg, cpodes };
const char* to_string(SimbodyIntegrator integrator);

// The axes the engine is handed the law's torque in. `body` is right (U_X is a body-axes torque);
// `ground` hands U_X's components over as a ground-axes torque, a negative control: the exact
// transient must then be missed (unless λ stays the identity).
enum class TorqueAxes { body, ground };
const char* to_string(TorqueAxes axes);

// A torque law closed on an engine in place of a law of the catalogue: U_X at (t, λ, ω_X, the
// program sample, M_X).
using ControlLaw = std::function<Eigen::Vector3d(double t, const Eigen::Quaterniond& lambda,
                                                 const Eigen::Vector3d& omega_x, const ProgramSample& program,
                                                 const Eigen::Vector3d& M)>;

struct ClosedLoopConfig {
  std::optional<Law> law;                                  // required unless `control`: any law of the catalogue
  // Instead of `law`: a classical baseline (runtime/flight/baseline_law.hpp) or any torque law, with
  // no controller states (s = ω0 = 0; LawOutput::eps_x is then Euler's equations' ω̇_X). Memory it
  // keeps (a hysteretic switch) is the caller's, committed from the observer between accepted
  // steps. λ(0) keeps the caller's sign (a law of the catalogue starts on λ°(0)'s hemisphere).
  ControlLaw control;
  LawGains gains = ScalarGains{1.0, 0.25};                 // of the law's structure
  // A negative control: the engine flies the law with these gains (of the law's structure, not
  // checked for stability) while the caller compares with the transient of `gains`. Empty: `gains`.
  std::optional<LawGains> applied_gains;
  TorqueAxes torque_axes = TorqueAxes::body;               // `ground`: a negative control
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Identity();  // J, body axes, about the mass centre
  double mass = 1.0;                                       // irrelevant to the rotation; > 0
  std::shared_ptr<const ProgramMotion> program;            // required
  ExternalTorque disturbance;                              // empty: M_X = 0
  // Applied by the engine but NOT told to the law (a negative control: the exact transient must
  // then be missed). Empty by default.
  ExternalTorque unmodelled_disturbance;
  Eigen::Quaterniond lambda0 = Eigen::Quaterniond::Identity();  // λ(0), unit
  Eigen::Vector3d omega_x0 = Eigen::Vector3d::Zero();          // ω_X(0), body axes
  double s0 = 1.0;       // controller states at t = 0 (sec. 5: s(0) = 1, ω0(0) = 0); regular laws only
  double omega00 = 0.0;
  double duration = 300.0;
  double output_interval = 1.0;
  // Simbody: the integrator's accuracy (relative; constraint tolerance the same) and the integrator.
  double accuracy = 1e-11;
  SimbodyIntegrator integrator = SimbodyIntegrator::runge_kutta_merson;
  // MuJoCo: the longest fixed RK4 step, s; each output interval is split into equal steps no
  // longer than it, so the output times are stepped to.
  double timestep = 1e-3;
  // false: the engine reports (and the observer is called) only at t = 0 and the output times, not
  // after every accepted step; the steps taken are the same (benchmarks time this).
  bool report_internal_steps = true;
};

struct ClosedLoopSample {
  double t = 0;
  Eigen::Quaterniond lambda;  // λ from the engine's quaternion (normalized, sign continuous)
  Eigen::Vector3d omega_x;    // ω_X, body axes
  double s = 0, omega0 = 0;   // controller states as the engine integrates them
  ProgramSample program;      // (λ°, ω_Z°, ε_Z°)(t)
  Eigen::Vector3d disturbance;  // M_X, body axes (the modelled part, which the law is told)
  LawOutput law;              // the law as applied at this state: ε_X, U_X, ṡ, ω̇0
  // The engine's own angular acceleration, body axes; (L1) says it equals law.eps_x.
  Eigen::Vector3d omega_x_dot;
  Eigen::Vector2d z_dot;      // the engine's rates of (s, ω0) as its integrator sees them
};

struct ClosedLoopStats {
  long steps = 0;            // accepted integrator steps
  long attempts = 0;         // attempted steps
  long realizations = 0;     // right-hand-side evaluations
  double wall_s = 0;         // wall-clock time of the integration, seconds
  double final_time = 0;
};

// Called with every accepted internal step (at_output false) and at t = 0 and every multiple of
// output_interval up to duration (at_output true); the output times are hit exactly, not
// interpolated. The sample is valid only during the call.
using ClosedLoopObserver = std::function<void(const ClosedLoopSample& sample, bool at_output)>;

// The checks every engine makes before building anything: std::invalid_argument naming the value
// (no program, a law and a control or neither, non-unit λ(0), non-finite ω_X(0), non-positive mass,
// duration, interval or accuracy, gains of another structure or unstable, applied gains of another
// structure, s(0) ≤ 0).
void require_valid_closed_loop(const ClosedLoopConfig& config);

// The law's output as the engine applies it at (t, λ, ω_X, program, states, M): the catalogue law
// with the applied gains, or `control` with Euler's equations' ε_X (J the law's inertia).
LawOutput applied_law(const ClosedLoopConfig& config, const InertiaTensor& inertia, double t,
                      const Eigen::Quaterniond& lambda, const Eigen::Vector3d& omega_x,
                      const ProgramSample& program, const LawStates& states, const Eigen::Vector3d& M);

// λ(0) as the engines start from it: normalized, on λ°(0)'s hemisphere for a law of the catalogue
// (as the onboard controller and the runtime loops do), the caller's sign for a `control`.
Eigen::Quaterniond start_attitude(const ClosedLoopConfig& config);

}  // namespace etalon
