#pragma once
// The generated law closing the loop on Simbody's rigid-body dynamics.
//
// One MobilizedBody::Free in a MultibodySystem, gravity off, body inertia the full (non-diagonal)
// tensor J about the mass centre at the body origin. Two Force::Custom elements act on it:
//   - the control: at every evaluation it reads λ and ω_X from Simbody's state, asks the program for
//     (λ°, ω_Z°, ε_Z°)(t), evaluates the generated law through etalon::Law::evaluate and applies U_X;
//     it allocates the controller states (s, ω0; zero for a law without states) as Simbody z variables in realizeTopology and
//     supplies their derivatives (ṡ, ω̇0) from the same law evaluation, so Simbody's integrator
//     advances body and controller together under one error control;
//   - the disturbance M_X(t, λ, ω_X), which the control is told so it compensates it.
// Simbody types stay inside the .cpp; see simbody_frames.hpp for the frame conventions.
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

// A torque law closed on Simbody in place of a law of the catalogue: U_X at (t, λ, ω_X, the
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
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Identity();  // J, body axes, about the mass centre
  double mass = 1.0;                                       // irrelevant to the rotation; > 0
  std::shared_ptr<const ProgramMotion> program;            // required
  ExternalTorque disturbance;                              // empty: M_X = 0
  // Applied by Simbody but NOT told to the law (a negative control: the exact transient must then
  // be missed). Empty by default.
  ExternalTorque unmodelled_disturbance;
  Eigen::Quaterniond lambda0 = Eigen::Quaterniond::Identity();  // λ(0), unit
  Eigen::Vector3d omega_x0 = Eigen::Vector3d::Zero();          // ω_X(0), body axes
  double s0 = 1.0;       // controller states at t = 0 (sec. 5: s(0) = 1, ω0(0) = 0); regular laws only
  double omega00 = 0.0;
  double duration = 300.0;
  double output_interval = 1.0;
  double accuracy = 1e-11;  // Simbody integrator accuracy (relative); constraint tolerance the same
  SimbodyIntegrator integrator = SimbodyIntegrator::runge_kutta_merson;
  // false: the integrator returns (and the observer is called) only at t = 0 and the output
  // times, not after every accepted step; the steps taken are the same (benchmarks time this).
  bool report_internal_steps = true;
};

struct ClosedLoopSample {
  double t = 0;
  Eigen::Quaterniond lambda;  // λ from Simbody's q (normalized, sign continuous)
  Eigen::Vector3d omega_x;    // ω_X = R_GBᵀ w_GB, body axes
  double s = 0, omega0 = 0;   // Simbody z states
  ProgramSample program;      // (λ°, ω_Z°, ε_Z°)(t)
  Eigen::Vector3d disturbance;  // M_X, body axes (the modelled part, which the law is told)
  LawOutput law;              // the generated law at this state: ε_X, U_X, ṡ, ω̇0
  // Simbody's own angular acceleration R_GBᵀ ẇ_GB, body axes; (L1) says it equals law.eps_x.
  Eigen::Vector3d omega_x_dot;
  Eigen::Vector2d z_dot;      // Simbody's z derivatives (ṡ, ω̇0) as the integrator sees them
};

struct ClosedLoopStats {
  long steps = 0;            // accepted integrator steps
  long attempts = 0;         // attempted steps
  long realizations = 0;     // realizations of the system (right-hand-side evaluations)
  double wall_s = 0;         // wall-clock time of the integration, seconds
  double final_time = 0;
};

// Called with every accepted internal step (at_output false) and at t = 0 and every multiple of
// output_interval up to duration (at_output true); the output times are hit exactly, not
// interpolated. The sample is valid only during the call.
using ClosedLoopObserver = std::function<void(const ClosedLoopSample& sample, bool at_output)>;

// Builds the Simbody system for `config` and integrates it. Throws std::invalid_argument for a bad
// configuration (no program, non-unit λ(0), non-positive duration/interval/accuracy, ...) and
// whatever evaluate_law or Simbody throw during the run.
ClosedLoopStats run_closed_loop(const ClosedLoopConfig& config, const ClosedLoopObserver& observer);

}  // namespace etalon
