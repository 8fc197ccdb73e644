#pragma once
// The envelope of a scenario's values and the work budget of a run (docs/scenario.md, "Envelope"):
// bounds beyond which a value is no spacecraft's or the run's arithmetic is not finite, and the
// work a run may ask for, estimated before it starts. Scenario files (case_scenario.cpp,
// design_scenario.cpp) and the command-line options of simulate, crosscheck and design check
// against them; a value outside is refused (exit 2) naming the file or option, the key and the bound.
#include "etalon/runtime/flight/inertia_tensor.hpp"
#include "etalon/runtime/flight/law.hpp"
#include "etalon/runtime/flight/law_gains.hpp"
#include "etalon/runtime/flight/program_motion.hpp"

#include <cstddef>
#include <functional>
#include <string>

namespace etalon::envelope {

// Physical bounds.
inline constexpr double max_duration_s = 1e7;       // s (116 days): duration, --duration, program T
inline constexpr double min_program_time_s = 1e-3;  // s: a reference or Euler program's T
inline constexpr double max_rate_hz = 1e4;          // Hz: controller.rate_hz
inline constexpr double min_output_interval_s = 1e-6;  // s
inline constexpr double max_rate = 1e3;             // rad/s: |initial.rate|, |rate_error|, program rates
inline constexpr double max_angle_deg = 360;        // deg: |angle_deg|, |true_anomaly0_deg|
inline constexpr double min_moment = 1e-6;          // kg m²: principal moments of inertia
inline constexpr double max_moment = 1e9;           // kg m²
inline constexpr double max_gain = 1e6;             // |each gain component| (1/s, 1/s²), laws and programs
inline constexpr double max_damping_ratio = 100;    // gains.zeta (the linearization's ζ)
inline constexpr double max_natural_frequency = 1e3;  // rad/s: gains.omega_n (ω_n² within max_gain)
inline constexpr double max_torque = 1e9;           // N m: |each disturbance component|
inline constexpr double max_torque_rate = 1e12;     // N m/s: actuator.max_rate
inline constexpr double max_gyro_error = 1;         // rad/s (or per sqrt(s)): gyro noise, bias, bias walk
inline constexpr double max_scale_factor_error = 0.5;  // |relative| gyro scale-factor error
inline constexpr double max_coning_amplitude = 10;  // rad: |b| of θ = a t + b sin(w t)
inline constexpr double min_orbit_parameter_m = 1;  // m
inline constexpr double max_orbit_parameter_m = 1e13;
inline constexpr double max_mu = 1e21;              // m³/s² (the Sun's is 1.3e20)
inline constexpr double max_mu_tolerance = 10;      // |μ| of a reference form is a few units

// Work budget, checked before the run.
inline constexpr double max_output_samples = 1e6;    // rows kept and written (a CSV row is ~400 bytes)
inline constexpr double max_controller_steps = 2e6;  // sampled run: steps, each kept (~150 bytes)
// Estimated steps of the continuous or Simbody loop: at Simbody's measured 0.14-0.25 ms a step,
// about a minute of run at most.
inline constexpr double max_integrator_steps = 2.5e5;
// Radians the loop's fastest motion turns in one integrator step, the estimate's step size. The
// fewest measured: Simbody's Runge-Kutta-Merson at 1e-11 on a lightly damped 1000 rad/s mode
// (p0 = 1, q0 = 1e6) turns 0.0044 rad a step (227 424 steps in 1 s); on the examples, whose fast
// motion decays, 0.02-0.2 rad. The runtime's Fehlberg 7(8) takes longer steps. docs/scenario.md.
inline constexpr double phase_per_step = 0.004;

}  // namespace etalon::envelope

namespace etalon {

// ρ: the largest |eigenvalue| of the law's reference form for its gains (1/ρ its fastest time
// constant).
double reference_rate(const Law& law, const LawGains& gains);
// The largest |ω_Z°| of the program on a 1000-point grid of [0, duration].
double program_peak_rate(const ProgramMotion& program, double duration);
// The principal moments of J within [min_moment, max_moment]; else why not ("" when they are).
std::string inertia_problem(const InertiaTensor& inertia);

// The work of one run, before it starts.
struct WorkEstimate {
  double output_samples = 0;    // rows: duration / output_interval + 1
  double controller_steps = 0;  // duration · rate_hz + 1 (0 for a continuous run)
  double integrator_steps = 0;  // duration · fastest / phase_per_step
  double memory_bytes = 0;      // the samples kept
};
WorkEstimate estimate_work(double duration, double output_interval, double rate_hz, double fastest);

// The loop's fastest rate, rad/s, for the step estimate: ρ + |ω_X(0)| + the program's peak rate
// + a frequency the program declares (a coning frequency, which a grid could alias).
// Refuses work beyond the budget through `fail(key, what)` (a [[noreturn]] that throws
// std::invalid_argument naming the file and `key`): the rows on `interval_key`, the controller
// steps on `rate_key`, the integrator steps on `duration_key`, each message stating the estimate
// and the bound.
void require_within_budget(const WorkEstimate& w, double duration, double fastest,
                           const std::string& duration_key, const std::string& interval_key,
                           const std::string& rate_key,
                           const std::function<void(const std::string&, const std::string&)>& fail);

}  // namespace etalon
