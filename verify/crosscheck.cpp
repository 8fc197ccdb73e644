#include "verify/crosscheck.hpp"

#include "etalon/runtime/design/exact_transient.hpp"
#include "etalon/runtime/design/modal_design.hpp"
#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/flight/require.hpp"
#include "etalon/runtime/scenario/scenario_envelope.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <utility>

namespace etalon {

namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

ScalarGains regime_gains(Regime regime) {
  switch (regime) {
    case Regime::underdamped: return ScalarGains(1.0, 0.5);
    case Regime::critical: return ScalarGains(1.0, 0.25);
    case Regime::overdamped: return ScalarGains(1.0, 0.16);
  }
  throw std::invalid_argument("unknown regime " + std::to_string(static_cast<int>(regime)));
}

double default_initial_error_deg(const Law& law) { return law.singular_at_180() ? 150.0 : 170.0; }

CrosscheckCase::CrosscheckCase(const Law& law_, std::string regime_, const LawGains& gains_)
    : CrosscheckCase(law_, std::move(regime_), gains_, default_initial_error_deg(law_)) {}

CrosscheckCase::CrosscheckCase(const Law& law_, std::string regime_, const LawGains& gains_,
                               double initial_error_deg_)
    : law(law_), regime(std::move(regime_)), gains(gains_), initial_error_deg(initial_error_deg_) {}

LawGains matrix_case_gains(int index) {
  switch (index) {
    case 0: return LawGains::matrix({1.0, 1.2, 0.9}, {0.05, -0.03, 0.04}, {0.5, 0.3, 0.4}, {0.02, 0.03, -0.02});
    case 1: return LawGains::matrix({1.4, 1.6, 1.2}, {-0.04, 0.06, 0.03}, {0.45, 0.6, 0.35}, {0.03, -0.02, 0.04});
    case 2: return LawGains::matrix({2.0, 1.8, 2.2}, {0.03, 0.05, -0.04}, {0.5, 0.45, 0.55}, {-0.02, 0.02, 0.03});
    default: break;
  }
  throw std::invalid_argument("matrix case index must be 0, 1 or 2, got " + std::to_string(index));
}

LawGains quaternion_case_gains(int index) {
  Eigen::Vector4d z1, z2;
  switch (index) {
    case 0: z1 << -0.45, 0.30, -0.20, 0.10; z2 << -0.70, -0.15, 0.25, 0.35; break;
    case 1: z1 << -0.40, 0.0, 0.0, 0.0; z2 << -0.85, 0.20, -0.30, 0.15; break;
    default:
      throw std::invalid_argument("quaternion case index must be 0 or 1, got " + std::to_string(index));
  }
  const QuaternionGainPair g = gains_from_roots(z1, z2);
  return LawGains::quaternion(g.p, g.q);
}

const char* quaternion_case_label(int index) {
  switch (index) {
    case 0: return "complex-roots";
    case 1: return "real-root";
    default: break;
  }
  throw std::invalid_argument("quaternion case index must be 0 or 1, got " + std::to_string(index));
}

std::shared_ptr<const ProgramMotion> program_motion(const CrosscheckScenario& scenario) {
  if (scenario.program) return scenario.program;
  return std::make_shared<ConingProgram>(scenario.program_lambda0, scenario.theta1, scenario.theta2);
}

CrosscheckScenario default_scenario() {
  CrosscheckScenario sc;
  sc.inertia << 12.0, -1.5, 0.8,
                -1.5, 9.0, -0.6,
                 0.8, -0.6, 7.0;  // kg m², principal moments ≈ 12.8, 8.8, 6.4
  sc.mass = 50.0;
  sc.program_lambda0 = Eigen::Quaterniond(0.9, 0.1, -0.3, 0.2).normalized();
  sc.theta1 = {0.05, 0.2, 0.3};   // spin about Z3: 0.05 t + 0.2 sin(0.3 t)
  sc.theta2 = {0.02, 0.25, 0.15};  // nutation about Z1: 0.02 t + 0.25 sin(0.15 t)
  SampleDisturbance& d = sc.disturbance;
  d.bias = Eigen::Vector3d(0.2, -0.15, 0.1);
  d.amplitude = Eigen::Vector3d(0.05, 0.08, -0.06);
  d.frequency = 0.4;
  d.gradient = 0.03;
  d.direction_xi = Eigen::Vector3d(0.3, -0.4, 0.8).normalized();
  d.inertia = sc.inertia;
  d.rate_gain << -0.05, 0.02, 0.0,
                  0.0, -0.04, 0.01,
                  0.01, 0.0, -0.03;
  sc.error_axis = Eigen::Vector3d(1.0, 2.0, -1.0).normalized();
  sc.initial_rate_error = Eigen::Vector3d(0.05, -0.04, 0.03);
  sc.duration = 300.0;
  sc.output_interval = 1.0;
  sc.accuracy = 1e-11;
  for (const Law& law : Law::catalogue()) {
    switch (law.gain_structure()) {
      case GainStructure::scalar:
        for (Regime r : {Regime::underdamped, Regime::critical, Regime::overdamped})
          sc.cases.emplace_back(law, to_string(r), regime_gains(r));
        break;
      case GainStructure::matrix:
        for (int i = 0; i < 3; ++i)
          sc.cases.emplace_back(law, std::string("matrix-") + static_cast<char>('a' + i),
                                matrix_case_gains(i));
        break;
      case GainStructure::quaternion:
        for (int i = 0; i < 2; ++i)
          sc.cases.emplace_back(law, quaternion_case_label(i), quaternion_case_gains(i));
        break;
    }
  }
  return sc;
}

CrosscheckScenario own_scenario(const Eigen::Matrix3d& inertia,
                                std::shared_ptr<const ProgramMotion> program, ExternalTorque torque,
                                std::optional<BodyState> initial) {
  CrosscheckScenario sc;
  sc.inertia = inertia;
  sc.mass = 1.0;
  sc.program_lambda0 = Eigen::Quaterniond::Identity();  // unused: `program` replaces the coning one
  sc.error_axis = Eigen::Vector3d::UnitX();
  sc.initial_rate_error = Eigen::Vector3d::Zero();
  sc.program = std::move(program);
  sc.torque_model = torque ? std::move(torque)
                           : ExternalTorque([](double, const Eigen::Quaterniond&, const Eigen::Vector3d&) {
                               return Eigen::Vector3d::Zero().eval();
                             });
  sc.initial_state = std::move(initial);
  return sc;
}

std::vector<CrosscheckCase> cases_of(const CrosscheckScenario& sc, const std::vector<std::string>& laws) {
  if (laws.empty()) return sc.cases;
  std::vector<Law> wanted;
  for (const std::string& key : laws) {
    const Law law = Law::find(key);
    if (std::none_of(sc.cases.begin(), sc.cases.end(), [&](const CrosscheckCase& c) { return c.law == law; }))
      throw std::invalid_argument(std::string("crosscheck: law ") + law.id() + " ('" + key +
                                  "') has no case in the scenario");
    wanted.push_back(law);
  }
  std::vector<CrosscheckCase> out;
  for (const CrosscheckCase& c : sc.cases)
    if (std::any_of(wanted.begin(), wanted.end(), [&](const Law& l) { return l == c.law; }))
      out.push_back(c);
  return out;
}

double mujoco_step_for(double fastest, double longest) {
  if (!(fastest > 0) || !std::isfinite(fastest)) return longest;
  return std::min(longest, kMujocoPhasePerStep / fastest);
}

double fastest_rate(const Law& law, const LawGains& gains, const BodyState& start, const ProgramMotion& program,
                    double duration) {
  return reference_rate(law, gains) + start.omega_x.norm() + program_peak_rate(program, duration);
}

double fastest_rate(const CrosscheckScenario& sc, const CrosscheckCase& c) {
  return fastest_rate(c.law, c.gains, crosscheck_start(sc, c), *program_motion(sc), sc.duration);
}

double mujoco_timestep(const CrosscheckScenario& sc, const CrosscheckCase& c) {
  return mujoco_step_for(fastest_rate(sc, c), sc.timestep);
}

void require_mujoco_steps(const std::string& run, double duration, double fastest, double longest) {
  const double h = mujoco_step_for(fastest, longest);
  const double steps = duration / h;
  if (!(steps <= kMaxMujocoSteps))
    throw std::invalid_argument("crosscheck " + run + ": duration " + format_number(duration) + " s takes " +
                                format_number(std::ceil(steps)) + " MuJoCo steps of " + format_number(h) +
                                " s (fastest rate " + format_number(fastest) + " rad/s), more than the " +
                                format_number(kMaxMujocoSteps) + " allowed");
}

void require_mujoco_budget(const CrosscheckScenario& sc, const CrosscheckCase& c) {
  require_mujoco_steps(std::string(c.law.id()) + " " + c.regime, sc.duration, fastest_rate(sc, c), sc.timestep);
}

BodyState crosscheck_start(const CrosscheckScenario& sc, const CrosscheckCase& c) {
  if (!sc.error_axis.allFinite() || sc.error_axis.norm() == 0)
    throw std::invalid_argument("crosscheck: error_axis must be finite and non-zero");
  if (!(std::isfinite(c.initial_error_deg) && c.initial_error_deg >= 0 && c.initial_error_deg <= 360))
    throw std::invalid_argument(std::string("crosscheck case ") + c.law.id() + " " + c.regime +
                                ": initial_error_deg must be finite and in [0, 360], got " +
                                format_number(c.initial_error_deg));
  if (sc.initial_state) return *sc.initial_state;
  const ProgramSample program0 = program_motion(sc)->at(0.0);
  const double phi = c.initial_error_deg * kPi / 180.0;
  const Eigen::Quaterniond nu_star0 =
      make_quaternion(std::cos(phi / 2), std::sin(phi / 2) * sc.error_axis.normalized());
  return BodyState{(program0.lambda * nu_star0).normalized(), program0.omega_z + sc.initial_rate_error};
}

CrosscheckResult run_crosscheck_case(const CrosscheckScenario& sc, const CrosscheckCase& c, Engine engine) {
  if (c.gains.structure() == GainStructure::scalar &&
      to_string(c.gains.scalar().regime()) != c.regime)
    throw std::invalid_argument(std::string("crosscheck case ") + c.law.id() + ": regime " +
                                c.regime + " but gains give " +
                                to_string(c.gains.scalar().regime()));

  const std::shared_ptr<const ProgramMotion> program = program_motion(sc);
  const ProgramSample program0 = program->at(0.0);
  const BodyState initial = crosscheck_start(sc, c);

  ClosedLoopConfig cfg;
  cfg.law = c.law;
  cfg.gains = c.gains;
  cfg.applied_gains = c.applied_gains;
  cfg.torque_axes = sc.torque_axes;
  cfg.inertia = sc.inertia;
  cfg.mass = sc.mass;
  cfg.program = program;
  cfg.disturbance = sc.torque_model ? sc.torque_model : ExternalTorque(sc.disturbance);
  cfg.unmodelled_disturbance = sc.unmodelled_disturbance;
  cfg.lambda0 = initial.lambda;
  cfg.omega_x0 = initial.omega_x;
  cfg.s0 = 1.0;
  cfg.omega00 = 0.0;
  cfg.duration = sc.duration;
  cfg.output_interval = sc.output_interval;
  cfg.accuracy = sc.accuracy;
  cfg.integrator = sc.integrator;
  if (engine == Engine::mujoco) {
    require_mujoco_budget(sc, c);
    cfg.timestep = mujoco_timestep(sc, c);
  }

  const LawStates states0 = c.law.state_count() == 2 ? LawStates(cfg.s0, cfg.omega00) : LawStates::Zero();
  const TransientStart start =
      transient_start(c.law, c.gains, cfg.lambda0, cfg.omega_x0, program0, states0);
  const LawTransient exact(c.law, c.gains, start);

  CrosscheckResult res;
  res.law = c.law.id();
  res.equations = c.law.equations();
  res.reference_form = c.law.reference_form();
  res.regime = c.regime;
  res.initial_error_deg = c.initial_error_deg;
  if (sc.initial_state) {  // the error angle φ of ν* = λ̄°(0)∘λ(0), in [0, 360]
    const Eigen::Quaterniond nu = program0.lambda.conjugate() * cfg.lambda0;
    res.initial_error_deg = 2 * std::atan2(nu.vec().norm(), nu.w()) * 180.0 / kPi;
  }
  res.engine = to_string(engine);
  res.integrator = integration_of(engine, cfg);
  res.gain_structure = to_string(c.gains.structure());
  res.gain_values.assign(c.gains.packed(), c.gains.packed() + c.gains.size());
  res.tolerance = sc.mu_tolerance;

  const ClosedLoopStats stats = run_on_engine(engine, cfg, [&](const ClosedLoopSample& x, bool at_output) {
    const Eigen::Vector4d mu =
        c.law.error(x.lambda, x.omega_x, x.program, LawStates(x.s, x.omega0), c.gains).x;
    const Eigen::Vector4d ref = exact.mu(x.t);
    const double err = (mu - ref).norm();
    if (!(err <= res.max_mu_error)) {  // also catches NaN
      res.max_mu_error = std::isnan(err) ? INFINITY : err;
      res.max_mu_error_time = x.t;
    }
    res.final_mu = mu.norm();
    if (at_output)
      res.rows.push_back({x.t, to_vector4(x.lambda), x.omega_x, x.s, x.omega0, mu, ref, x.law.torque});
  });
  res.wall_s = stats.wall_s;
  res.simulated_s = stats.final_time;
  res.steps = stats.steps;
  res.realizations = stats.realizations;
  return res;
}

std::vector<CrosscheckResult> run_crosscheck(const CrosscheckScenario& scenario, Engine engine) {
  std::vector<CrosscheckResult> out;
  out.reserve(scenario.cases.size());
  for (const CrosscheckCase& c : scenario.cases) out.push_back(run_crosscheck_case(scenario, c, engine));
  return out;
}

std::string csv_file_name(const CrosscheckResult& r) { return r.law + "_" + r.regime + ".csv"; }

void write_csv(const CrosscheckResult& r, const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error("cannot write " + path);
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> guard(f, &std::fclose);
  std::fputs("t,q0,q1,q2,q3,w1,w2,w3,s,om0,mu0,mu1,mu2,mu3,ref0,ref1,ref2,ref3,u1,u2,u3\n", f);
  for (const CrosscheckRow& x : r.rows) {
    std::fprintf(f, "%.17g", x.t);
    for (int i = 0; i < 4; ++i) std::fprintf(f, ",%.17g", x.q[i]);
    for (int i = 0; i < 3; ++i) std::fprintf(f, ",%.17g", x.w[i]);
    std::fprintf(f, ",%.17g,%.17g", x.s, x.om0);
    for (int i = 0; i < 4; ++i) std::fprintf(f, ",%.17g", x.mu[i]);
    for (int i = 0; i < 4; ++i) std::fprintf(f, ",%.17g", x.ref[i]);
    for (int i = 0; i < 3; ++i) std::fprintf(f, ",%.17g", x.u[i]);
    std::fputc('\n', f);
  }
  const bool write_error = std::ferror(f) != 0;
  if (std::fclose(guard.release()) != 0 || write_error)
    throw std::runtime_error("error writing " + path);
}

}  // namespace etalon
