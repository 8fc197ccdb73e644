#pragma once
// Cross-check on a rigid-body engine: each case closes the loop of one law of the generated catalogue
// (torque from its generated kernel) on Simbody's or MuJoCo's rigid-body dynamics (engine.hpp) and
// compares
// the simulated variable of its reference form (μ = N − 1, μ* = N* − 1, y or z; Law::error) with the
// exact transient (LawTransient: (3.2)/(3.4)/(3.6) or (3.8)) whose constants (3.7) come from the
// same initial state.
#include "etalon/runtime/flight/body_state.hpp"
#include "etalon/runtime/flight/external_torque.hpp"
#include "etalon/runtime/flight/law.hpp"
#include "etalon/runtime/flight/law_gains.hpp"
#include "etalon/runtime/flight/coning_program.hpp"
#include "etalon/runtime/flight/scalar_gains.hpp"
#include "verify/disturbance.hpp"
#include "verify/engine.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace etalon {

// MuJoCo's step in the cross-checks (docs/crosscheck.md): at most kMujocoTimestep, s
// (CrosscheckScenario::timestep), and short enough that the case's fastest motion turns at most
// kMujocoPhasePerStep radians a step: MuJoCo's quaternion update is of second order, and at 1e-3 s
// on the built-in cases (fastest ≈ 1 rad/s) its error stays a decade under the 1e-7 tolerance.
// A run of more than kMaxMujocoSteps steps (about a minute at the measured ~6 µs a step) is refused
// before it starts.
inline constexpr double kMujocoTimestep = 1e-3;
inline constexpr double kMujocoPhasePerStep = 2e-3;
inline constexpr double kMaxMujocoSteps = 1e7;
// min(longest, kMujocoPhasePerStep / fastest), fastest in rad/s.
double mujoco_step_for(double fastest, double longest = kMujocoTimestep);

// The initial error a law's cases start from by default: 150° for a law singular at φ = 180°
// (Law::singular_at_180: it divides by ν0, and its loop is linear only while ν0 keeps its sign),
// 170° for a regular one.
double default_initial_error_deg(const Law& law);

struct CrosscheckCase {
  // initial_error_deg = default_initial_error_deg(law).
  CrosscheckCase(const Law& law, std::string regime, const LawGains& gains);
  CrosscheckCase(const Law& law, std::string regime, const LawGains& gains, double initial_error_deg);

  Law law;
  std::string regime;  // scalar gains: to_string(gains.regime()), checked; else a label ("matrix-a")
  LawGains gains;
  // φ of the initial error λ(0) = λ°(0)∘(cos(φ/2) + e sin(φ/2)), degrees, finite and in [0, 360]
  // (checked by run_crosscheck_case).
  double initial_error_deg;
  // A negative control: the engine flies the law with these gains while μ is compared with the
  // transient of `gains` (ClosedLoopConfig::applied_gains). Empty: `gains`.
  std::optional<LawGains> applied_gains{};
};

// Matrix gains of the three matrix cases "matrix-a", "matrix-b", "matrix-c" (index 0, 1, 2):
// unequal diagonals and non-zero skew parts, stable for both (1.1) and (1.2) (the two forms'
// 6×6 systems have one spectrum: det(s²E + s(P0 ± K(p_v)) + Q0 ± K(q_v)) is the same polynomial,
// the − one being the transpose). a: P0 = diag(1, 1.2, 0.9), Q0 = diag(0.5, 0.3, 0.4), mostly
// underdamped; b: P0 = diag(1.4, 1.6, 1.2), Q0 = diag(0.45, 0.6, 0.35); c: P0 = diag(2, 1.8, 2.2),
// Q0 = diag(0.5, 0.45, 0.55), overdamped; skew parts |p_v|, |q_v| ≤ 0.08. The largest real parts of
// the eigenvalues are −0.36, −0.44, −0.29 (< −0.1, checked in tests/test_verify_simbody.cpp), so
// 300 s decay by e^{-87} or more. std::invalid_argument for another index.
LawGains matrix_case_gains(int index);

// Quaternion gains of the two quaternion cases, built by gains_from_roots (modal design, sec. 3.2)
// from chosen roots of (3.9) z² + p∘z + q = 0, both with non-zero vector parts p_v, q_v:
// "complex-roots" (index 0): z1 = −0.45 + 0.30 i1 − 0.20 i2 + 0.10 i3, z2 = −0.70 − 0.15 i1 +
// 0.25 i2 + 0.35 i3, so every eigenvalue z_i0 ± i|z_iv| of (1.11) is one of two complex-conjugate
// pairs; "real-root" (index 1): z1 = −0.40 (real), z2 = −0.85 + 0.20 i1 − 0.30 i2 + 0.15 i3, so four
// eigenvalues are the real −0.40 and four the pair −0.85 ± 0.39i. (Two real roots would force real p,
// q, i.e. scalar gains, so a real root comes paired with a quaternion one.) The sec. 3.2 stability
// tests (roots and Routh–Hurwitz) call both stable (checked in tests/test_verify_simbody.cpp).
// std::invalid_argument for another index.
LawGains quaternion_case_gains(int index);
const char* quaternion_case_label(int index);   // "complex-roots", "real-root"

// Stated gains of the three regimes: p0 = 1 and q0 = 0.5 (underdamped, ζ = 0.71, roots −0.5 ± 0.5i),
// 0.25 (critical, double root −0.5), 0.16 (overdamped, roots −0.2 and −0.8).
ScalarGains regime_gains(Regime regime);

struct CrosscheckScenario {
  Eigen::Matrix3d inertia;  // J, body axes, non-diagonal
  double mass = 1.0;
  // Program motion: ConingProgram(program_lambda0, theta1, theta2).
  Eigen::Quaterniond program_lambda0;
  ConingAngle theta1, theta2;
  SampleDisturbance disturbance;  // M_X applied by Simbody and compensated by the law
  // Applied by Simbody only; the law is not told (negative control). Empty by default.
  ExternalTorque unmodelled_disturbance;
  // Initial state: λ(0) = λ°(0)∘(cos(φ/2) + e sin(φ/2)), i.e. ν*(0) a rotation by φ about e
  // (program/body axes), φ the case's initial_error_deg; ω_X(0) = ω_Z°(0) + initial_rate_error;
  // s(0) = 1, ω0(0) = 0.
  Eigen::Vector3d error_axis;
  Eigen::Vector3d initial_rate_error;
  // A scenario's own case (sec. 4 program motions, scenario files): when set, `program` replaces the
  // coning program, `torque_model` replaces `disturbance` (Simbody applies it, the law is told it),
  // and `initial_state` replaces the start from φ, error_axis and initial_rate_error.
  std::shared_ptr<const ProgramMotion> program;
  ExternalTorque torque_model;
  std::optional<BodyState> initial_state;
  double duration = 300.0;         // simulated seconds
  double output_interval = 1.0;    // rows every output_interval seconds
  double accuracy = 1e-11;         // Simbody integrator accuracy
  SimbodyIntegrator integrator = SimbodyIntegrator::runge_kutta_merson;
  // MuJoCo's longest RK4 step, s (mujoco_closed_loop.hpp): its quaternion update is of second order
  // (docs/crosscheck.md), so the step is short enough that MuJoCo's own error over 300 s stays a
  // decade under mu_tolerance.
  double timestep = kMujocoTimestep;
  // A negative control: `ground` hands the law's torque to the engine in the wrong axes.
  TorqueAxes torque_axes = TorqueAxes::body;
  double mu_tolerance = 1e-7;      // requirement on max |μ_sim − μ_exact|
  std::vector<CrosscheckCase> cases;
};

// The scenario's program motion: `program` when set, else ConingProgram(program_lambda0, theta1,
// theta2).
std::shared_ptr<const ProgramMotion> program_motion(const CrosscheckScenario& scenario);

// Every law of the catalogue with three cases each: scalar gains, the three regimes (regime_gains);
// matrix gains, matrix_case_gains(0, 1, 2) labelled "matrix-a", "matrix-b", "matrix-c"; quaternion
// gains, quaternion_case_gains(0, 1) labelled by quaternion_case_label. Each case from the law's
// default_initial_error_deg (150° singular, 170° regular), non-zero rate error, 300 s, accuracy
// 1e-11, non-diagonal J, coning program, disturbance with all four parts.
CrosscheckScenario default_scenario();

// A scenario for one's own case (sec. 4 program motions, scenario files), independent of the
// built-in cases: J (mass 1), `program`, `torque` (empty: M_X = 0) and, if given, an absolute
// start; otherwise each case starts from its φ about (1, 0, 0) with no rate error. Duration 300 s,
// rows every 1 s, accuracy 1e-11, RungeKuttaMerson, tolerance 1e-7; no cases.
CrosscheckScenario own_scenario(const Eigen::Matrix3d& inertia,
                                std::shared_ptr<const ProgramMotion> program, ExternalTorque torque,
                                std::optional<BodyState> initial = std::nullopt);

// The cases of `scenario` whose law is one of `laws` (by id or equations, Law::find: an unknown
// one is std::invalid_argument naming it), in scenario order; every case when `laws` is empty.
// std::invalid_argument naming a law of the catalogue that has no case in the scenario.
std::vector<CrosscheckCase> cases_of(const CrosscheckScenario& scenario,
                                     const std::vector<std::string>& laws);

struct CrosscheckRow {
  double t;
  Eigen::Vector4d q;    // λ, scalar first (the engine's quaternion, normalized)
  Eigen::Vector3d w;    // ω_X, body axes
  double s, om0;        // controller states (Simbody's z, MuJoCo's activations)
  Eigen::Vector4d mu;   // simulated variable of the law's form (Law::error(...).x)
  Eigen::Vector4d ref;  // exact μ(t), LawTransient from transient_start
  Eigen::Vector3d u;    // U_X, body axes
};

struct CrosscheckResult {
  std::string law;        // the law's id, e.g. "law_5_7_5_12"
  std::string equations;  // e.g. "(5.7)-(5.12)"
  std::string reference_form;  // e.g. "(1.4)"
  std::string regime;     // "underdamped", "critical", "overdamped"; "matrix-a" ...
  double initial_error_deg = 0;  // the case's initial error φ, degrees
  std::string engine;     // "simbody", "mujoco" (to_string(Engine))
  std::string integrator; // Simbody's integrator name, or MuJoCo's "RK4, h = 0.001 s"
  std::string gain_structure;      // "scalar", "matrix", "quaternion"
  std::vector<double> gain_values; // packed in the generated struct's order (scalar: p0, q0)
  double max_mu_error = 0;       // max over every accepted step of |μ_sim − μ_exact| (4-D norm)
  double max_mu_error_time = 0;  // where it occurred
  double final_mu = 0;           // |μ_sim| at the end
  double wall_s = 0;             // wall-clock seconds of the engine's run
  double simulated_s = 0;        // simulated seconds
  long steps = 0;                // accepted integrator steps
  long realizations = 0;         // system realizations (right-hand-side evaluations)
  double tolerance = 0;          // the scenario's mu_tolerance
  bool passed() const { return max_mu_error <= tolerance; }
  std::vector<CrosscheckRow> rows;  // at t = 0, output_interval, …, duration
};

// The case's fastest rate, rad/s: ρ of its reference form + |ω_X(0)| + the program's peak rate
// (scenario_envelope.hpp), and MuJoCo's step for it (mujoco_step_for with the scenario's timestep).
double fastest_rate(const Law& law, const LawGains& gains, const BodyState& start, const ProgramMotion& program,
                    double duration);
double fastest_rate(const CrosscheckScenario& scenario, const CrosscheckCase& c);
double mujoco_timestep(const CrosscheckScenario& scenario, const CrosscheckCase& c);
// std::invalid_argument naming `run` and the duration when duration / mujoco_step_for(fastest,
// longest) exceeds kMaxMujocoSteps; require_mujoco_budget: for the case.
void require_mujoco_steps(const std::string& run, double duration, double fastest, double longest = kMujocoTimestep);
void require_mujoco_budget(const CrosscheckScenario& scenario, const CrosscheckCase& c);

// The start of case `c`: the scenario's initial_state, else λ(0) = λ°(0)∘(cos(φ/2) + e sin(φ/2))
// and ω_X(0) = ω_Z°(0) + initial_rate_error (s(0) = 1, ω0(0) = 0 for a regular law).
BodyState crosscheck_start(const CrosscheckScenario& scenario, const CrosscheckCase& c);

// One result per scenario case, in order, on `engine`. Throws std::invalid_argument for an inconsistent case
// (scalar gains whose regime is not the case's, an initial error not finite or outside [0, 360],
// matrix gains that are not stable) or scenario, and Law::error's refusal of a singular law's start
// within its margin of φ = 180°; does not throw when the tolerance is missed (see passed()).
std::vector<CrosscheckResult> run_crosscheck(const CrosscheckScenario& scenario, Engine engine = Engine::simbody);
CrosscheckResult run_crosscheck_case(const CrosscheckScenario& scenario, const CrosscheckCase& c,
                                     Engine engine = Engine::simbody);

// CSV of result.rows with the header
// t,q0,q1,q2,q3,w1,w2,w3,s,om0,mu0,mu1,mu2,mu3,ref0,ref1,ref2,ref3,u1,u2,u3
// (17 significant digits). Throws std::runtime_error if the file cannot be written.
void write_csv(const CrosscheckResult& result, const std::string& path);
// "<law id>_<regime>.csv", e.g. "law_5_7_5_12_critical.csv".
std::string csv_file_name(const CrosscheckResult& result);

}  // namespace etalon
