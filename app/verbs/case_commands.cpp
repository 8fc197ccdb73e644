#include "app/verbs/case_commands.hpp"

#include "verify/scenario_crosscheck.hpp"
#include "etalon/runtime/scenario/case_scenario.hpp"
#include "app/cli/cli_checks.hpp"
#include "app/cli/exit_status.hpp"
#include "app/cli/output_files.hpp"
#include "etalon/runtime/scenario/echoed_text.hpp"
#include "etalon/runtime/flight/controller_divergence.hpp"
#include "etalon/runtime/flight/quaternion.hpp"
#include "verify/crosscheck.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <vector>

namespace etalon::app {

namespace {

using nlohmann::json;

json controller_json(const ScenarioCase& c) {
  if (c.rate_hz > 0 && c.setup.torque_form == SampledTorque::mid_interval)  // the default form is not echoed
    return json{{"rate_hz", c.rate_hz}, {"torque", "mid_interval"}};
  return c.rate_hz > 0 ? json{{"rate_hz", c.rate_hz}} : json("continuous");
}

// The inputs of a case's run, which no output may overwrite.
void declare_inputs(OutputFiles& out, const ScenarioCase& c) {
  out.input("scenario file", c.path);
  if (!c.spec.stream_csv.empty()) out.input("tracking stream (program.csv)", c.spec.stream_csv);
}

// The key a refusal of the runtime during the run comes from.
std::string refusal_key(const ScenarioCase& c, const std::string& what) {
  if (c.rate_hz > 0 && what.rfind("dt = ", 0) == 0) return "controller.rate_hz";
  if (what.find("external torque") != std::string::npos) return "disturbance";
  if (what.find("program") != std::string::npos) return "program";
  return c.spec.initial ? "initial" : "angle_deg";
}

// Runs `run`, turning the runtime's refusal into one naming the file and the key.
template <class F>
auto refused_with_key(const ScenarioCase& c, F&& run) -> decltype(run()) {
  try {
    return run();
  } catch (const std::invalid_argument& e) {
    FileError(c.path).bad_key(refusal_key(c, e.what()), std::string("refused during the run: ") + e.what());
  }
}

// A loop that did not stay finite, or diverged: the outcome of the run (exit 1), not a result.
struct Divergence {
  std::string state, message;
  std::optional<double> value;
  double time = 0;
  std::string likely_cause;
};

std::optional<std::string> first_non_finite(const FlownRun& r) {
  const std::pair<const char*, double> figures[] = {{"final_error_deg", r.final_error_deg},
                                                     {"max_torque", r.max_torque},
                                                     {"max_mu_error", r.max_mu_error},
                                                     {"end_time", r.end_time}};
  for (const auto& [name, x] : figures)
    if (!std::isfinite(x)) return std::string(name);
  for (const LoopSample& s : r.samples)
    if (!s.lambda.coeffs().allFinite() || !s.omega_x.allFinite() || !std::isfinite(s.s) ||
        !std::isfinite(s.omega0) || !s.torque.allFinite() || !s.mu.allFinite())
      return "the sample at t = " + format_number(s.t);
  for (const Eigen::Vector4d& m : r.exact_mu)
    if (!m.allFinite()) return std::string("exact transient");
  return std::nullopt;
}

std::optional<std::string> first_non_finite(const CrosscheckResult& r) {
  const std::pair<const char*, double> figures[] = {{"max_mu_error", r.max_mu_error},
                                                     {"final_mu", r.final_mu},
                                                     {"initial_error_deg", r.initial_error_deg}};
  for (const auto& [name, x] : figures)
    if (!std::isfinite(x)) return std::string(name);
  for (const CrosscheckRow& row : r.rows)
    if (!row.q.allFinite() || !row.w.allFinite() || !std::isfinite(row.s) || !std::isfinite(row.om0) ||
        !row.mu.allFinite() || !row.ref.allFinite() || !row.u.allFinite())
      return "the row at t = " + format_number(row.t);
  return std::nullopt;
}

json divergence_json(const ScenarioCase& c, const Divergence& d) {
  json j = {{"scenario", c.path}, {"law", c.law_name()}, {"equations", c.law_equations()},
            {"controller", controller_json(c)}, {"status", "diverged"}, {"diverged_state", d.state},
            {"diverged_time_s", d.time}, {"message", d.message},
            {"likely_cause", d.likely_cause.empty() ? json(nullptr) : json(d.likely_cause)}};
  if (c.baseline) j["baseline"] = true;
  if (d.value && std::isfinite(*d.value)) j["diverged_value"] = *d.value;
  return j;
}

// The settling time as simulate reports it: the end time when φ is still above the level there.
double settled(const FlownRun& r) { return std::isfinite(r.settling_time) ? r.settling_time : r.end_time; }

struct SimulateOptions {
  std::string scenario, csv, json_path;
  double duration = 0;
  CLI::Option *o_csv = nullptr, *o_json = nullptr;
};

int run_simulate(const SimulateOptions& o) {
  const ScenarioCase c = load_case(o.scenario, o.duration);
  OutputFiles out;
  declare_inputs(out, c);
  const std::string csv = o.o_csv->count() ? out.add("--csv", o.csv) : "";
  const std::string json_file = o.o_json->count() ? out.add("--json", o.json_path) : "";
  std::printf("scenario: %s\n          %s\n", terminal_text(o.scenario, kEchoPathChars).c_str(), describe(c).c_str());
  const std::string law = c.law_name();
  // fly() refuses before the run what the reader let through only if the two disagree (naming the
  // key then); after the start, a divergence is the run's outcome: the state, the time, the cause.
  const FlownRun run = refused_with_key(c, [&] { return fly(c); });
  std::optional<Divergence> diverged;
  if (run.diverged) {
    const RunDivergence& d = *run.diverged;
    diverged = Divergence{d.state, d.message, d.value, d.time, d.likely_cause};
  } else if (const auto bad = first_non_finite(run)) {
    diverged = Divergence{*bad, "the loop's " + *bad + " is not finite: the run did not stay finite", std::nullopt,
                          run.end_time, ""};
  }
  if (diverged) {   // the summary says so; no CSV is written
    std::fprintf(stderr, "simulate: %s\n", terminal_text(diverged->message, 400).c_str());
    std::printf("simulate: %s: diverged (%s", law.c_str(), diverged->state.c_str());
    if (diverged->value && std::isfinite(*diverged->value)) std::printf(" = %.6g", *diverged->value);
    std::printf(" at t = %.6g s)", diverged->time);
    if (!diverged->likely_cause.empty()) std::printf("; likely cause: %s", diverged->likely_cause.c_str());
    std::printf("\n");
    if (!csv.empty()) out.discard(o.csv);
    if (!json_file.empty()) write_json_file(json_file, divergence_json(c, *diverged));
    out.commit();
    return kCheckFailed;
  }
  if (c.baseline) {
    if (!csv.empty()) write_baseline_csv(run, csv);
    std::printf("simulate: %s (classical baseline, not in the paper, not proved), %.0f s, final error %.3e deg, "
                "max |U_X| %.4g N m, settling to %g deg %.4g s (linearized prediction %.4g s), "
                "max |phi - phi_lin| %.3g deg, %d sign switches%s: ok\n",
                law.c_str(), run.end_time, run.final_error_deg, run.max_torque, baseline_settle_deg, settled(run),
                run.predicted_settling_time, run.max_phi_deviation_deg, run.sign_switches,
                c.setup.plant.actuator.limits_torque() || c.setup.plant.actuator.limits_rate()
                    ? (", saturated " + format_number(run.saturated_time) + " s").c_str()
                    : "");
    if (!json_file.empty())
      write_json_file(json_file, {{"scenario", o.scenario},
                                  {"law", law},
                                  {"equations", c.law_equations()},
                                  {"baseline", true},
                                  {"prediction", "small-angle linearization (not an exact transient)"},
                                  {"zeta", c.baseline->zeta},
                                  {"omega_n", c.baseline->omega_n},
                                  {"hysteresis", c.baseline->baseline().has_hysteresis()
                                                     ? json(c.baseline->hysteresis)
                                                     : json(nullptr)},
                                  {"controller", controller_json(c)},
                                  {"duration_s", run.end_time},
                                  {"samples", run.run_samples},
                                  {"final_error_deg", run.final_error_deg},
                                  {"max_torque", run.max_torque},
                                  {"settle_deg", baseline_settle_deg},
                                  {"settling_time_s", settled(run)},
                                  {"predicted_settling_time_s", run.predicted_settling_time},
                                  {"max_phi_deviation_deg", run.max_phi_deviation_deg},
                                  {"sign_switches", run.sign_switches},
                                  {"saturated_s", run.saturated_time},
                                  {"status", "ok"}});
    out.commit();
    return kOk;
  }
  const bool ok = run.passed(c.mu_tolerance);
  const char* status = ok ? "ok" : "tolerance_exceeded";
  if (!csv.empty()) write_simulated_csv(run, csv);
  std::printf("simulate: %s, %.0f s, final error %.3e deg, max |U_X| %.4g N m, max |mu - mu_exact| %.3e "
              "(tolerance %.1e)%s: %s\n",
              law.c_str(), run.end_time, run.final_error_deg, run.max_torque, run.max_mu_error, c.mu_tolerance,
              c.setup.plant.actuator.limits_torque() || c.setup.plant.actuator.limits_rate()
                  ? (", saturated " + format_number(run.saturated_time) + " s").c_str()
                  : "",
              status);
  if (!json_file.empty())
    write_json_file(json_file, {{"scenario", o.scenario},
                                {"law", law},
                                {"equations", c.law_equations()},
                                {"controller", controller_json(c)},
                                {"duration_s", run.end_time},
                                {"samples", run.run_samples},
                                {"final_error_deg", run.final_error_deg},
                                {"max_torque", run.max_torque},
                                {"max_mu_error", run.max_mu_error},
                                {"max_mu_error_time", run.max_mu_error_time},
                                {"saturated_s", run.saturated_time},
                                {"mu_tolerance", c.mu_tolerance},
                                {"status", status}});
  out.commit();
  return ok ? kOk : kCheckFailed;
}

}  // namespace

void write_simulated_csv(const FlownRun& run, const std::string& p) {
  write_text_file(p, [&](std::FILE* f) {
    std::fputs("t,q0,q1,q2,q3,w1,w2,w3,s,om0,mu0,mu1,mu2,mu3,ref0,ref1,ref2,ref3,u1,u2,u3\n", f);
    for (std::size_t k = 0; k < run.samples.size(); ++k) {
      const LoopSample& x = run.samples[k];
      const Eigen::Vector4d q = to_vector4(x.lambda), ref = run.exact_mu[k];
      std::fprintf(f, "%.17g", x.t);
      for (int i = 0; i < 4; ++i) std::fprintf(f, ",%.17g", q[i]);
      for (int i = 0; i < 3; ++i) std::fprintf(f, ",%.17g", x.omega_x[i]);
      std::fprintf(f, ",%.17g,%.17g", x.s, x.omega0);
      for (int i = 0; i < 4; ++i) std::fprintf(f, ",%.17g", x.mu[i]);
      for (int i = 0; i < 4; ++i) std::fprintf(f, ",%.17g", ref[i]);
      for (int i = 0; i < 3; ++i) std::fprintf(f, ",%.17g", x.torque[i]);
      std::fputc('\n', f);
    }
  });
}

void write_baseline_csv(const FlownRun& run, const std::string& p) {
  write_text_file(p, [&](std::FILE* f) {
    // ν* = λ̄°∘λ on the body's integrated sign, the law's sign, φ and its linearized prediction.
    std::fputs("t,q0,q1,q2,q3,w1,w2,w3,nu0,nu1,nu2,nu3,sign,phi_deg,phi_lin_deg,u1,u2,u3\n", f);
    for (std::size_t k = 0; k < run.samples.size(); ++k) {
      const LoopSample& x = run.samples[k];
      const Eigen::Vector4d q = to_vector4(x.lambda);
      std::fprintf(f, "%.17g", x.t);
      for (int i = 0; i < 4; ++i) std::fprintf(f, ",%.17g", q[i]);
      for (int i = 0; i < 3; ++i) std::fprintf(f, ",%.17g", x.omega_x[i]);
      for (int i = 0; i < 4; ++i) std::fprintf(f, ",%.17g", x.mu[i]);
      std::fprintf(f, ",%d,%.17g,%.17g", x.sign, run.phi_deg[k], run.predicted_phi_deg[k]);
      for (int i = 0; i < 3; ++i) std::fprintf(f, ",%.17g", x.torque[i]);
      std::fputc('\n', f);
    }
  });
}

CLI::App* add_simulate_command(CLI::App& app) {
  auto o = std::make_shared<SimulateOptions>();
  CLI::App* s = app.add_subcommand("simulate", "run a scenario file's case in the runtime closed loop");
  s->add_option("scenario", o->scenario, "scenario file (docs/scenario.md)")->required();
  o->o_csv = s->add_option("--csv", o->csv, "write the samples as CSV (columns as crosscheck --csv)");
  o->o_json = s->add_option("--json", o->json_path, "write the summary as JSON");
  s->add_option("--duration", o->duration, "simulated seconds instead of the file's")->check(duration_check());
  s->callback([o] {
    int status = kOk;
    try {
      status = run_simulate(*o);
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "etalon: %s\n", e.what());
      status = kBadInput;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "etalon: internal error: %s\n", terminal_text(e.what(), 400).c_str());
      status = kInternalError;
    }
    if (status != kOk) throw CLI::RuntimeError(status);
  });
  return s;
}

namespace {

void write_baseline_crosscheck_csv(const BaselineCrosscheck& r, const std::string& p) {
  write_text_file(p, [&](std::FILE* f) {
    std::fputs("t,q0,q1,q2,q3,w1,w2,w3,phi_simbody_deg,phi_runtime_deg,phi_lin_deg,u1,u2,u3\n", f);
    for (const BaselineCrosscheck::Row& x : r.rows) {
      std::fprintf(f, "%.17g", x.t);
      for (int i = 0; i < 4; ++i) std::fprintf(f, ",%.17g", x.q[i]);
      for (int i = 0; i < 3; ++i) std::fprintf(f, ",%.17g", x.w[i]);
      std::fprintf(f, ",%.17g,%.17g,%.17g", x.phi_simbody_deg, x.phi_runtime_deg, x.phi_lin_deg);
      for (int i = 0; i < 3; ++i) std::fprintf(f, ",%.17g", x.u[i]);
      std::fputc('\n', f);
    }
  });
}

// A baseline on Simbody: checked against the runtime loop, set beside its linearized prediction.
int crosscheck_baseline(const ScenarioCase& c, OutputFiles& out, const std::string& json_file, const std::string& csv,
                        const std::string& csv_path) {
  BaselineCrosscheck r;
  try {
    r = refused_with_key(c, [&] { return crosscheck_baseline_on_simbody(c); });
  } catch (const std::runtime_error& d) {
    std::printf("crosscheck: %s: diverged (%s)\n", c.law_name().c_str(), d.what());
    if (!csv.empty()) out.discard(csv_path);
    if (!json_file.empty()) write_json_file(json_file, divergence_json(c, Divergence{"loop", d.what(), std::nullopt, 0, ""}));
    out.commit();
    return kCheckFailed;
  }
  std::printf("%-30s %-10s %-22s %-20s %-8s %s\n", "law", "error_deg", "max|phi_sb-phi_rt|_deg", "max|phi-phi_lin|_deg",
              "steps", "wall_s");
  std::printf("%-30s %-10.1f %-22.3e %-20.3g %-8ld %.2f %s\n", c.law_name().c_str(), r.rows.front().phi_simbody_deg,
              r.max_runtime_deviation_deg, r.max_phi_deviation_deg, r.steps, r.wall_s,
              r.passed() ? "" : "EXCEEDS TOLERANCE");
  if (!csv.empty()) write_baseline_crosscheck_csv(r, csv);
  if (!json_file.empty())
    write_json_file(json_file, {{"scenario", c.path},
                                {"cases", json::array({{{"law", c.law_name()}, {"equations", c.law_equations()},
                                                        {"baseline", true},
                                                        {"reference_form", nullptr},
                                                        {"compared_with", "the runtime loop (check) and the small-angle "
                                                                          "linearization (figure, not an exact transient)"},
                                                        {"initial_error_deg", r.rows.front().phi_simbody_deg},
                                                        {"max_runtime_deviation_deg", r.max_runtime_deviation_deg},
                                                        {"rows_compared", r.rows_compared},
                                                        {"max_phi_deviation_deg", r.max_phi_deviation_deg},
                                                        {"duration_s", c.duration}, {"wall_s", r.wall_s},
                                                        {"steps", r.steps}, {"tolerance_deg", r.tolerance_deg},
                                                        {"status", r.passed() ? "ok" : "tolerance_exceeded"}}})}});
  out.commit();
  std::printf("crosscheck: %s (classical baseline, not proved: Simbody against the runtime loop within %.1e deg at "
              "%zu rows; the linearized prediction is a figure)\n",
              r.passed() ? "within tolerance" : "FAILED", r.tolerance_deg, r.rows_compared);
  return r.passed() ? kOk : kCheckFailed;
}

}  // namespace

int crosscheck_case(const std::string& scenario, const std::string& json_path, bool has_json,
                    const std::string& csv_dir, bool has_csv, double duration) {
  const ScenarioCase c = load_case(scenario, duration);
  OutputFiles out;
  declare_inputs(out, c);
  const std::string json_file = has_json ? out.add("--json", json_path) : "";
  std::string csv, csv_path;
  if (has_csv) {
    out.directory("--csv", csv_dir);
    // "baseline_quaternion_pd.csv" for a baseline (no ':' in a file name).
    csv_path = csv_dir + "/" + (c.baseline ? "baseline_" + c.baseline->id
                                           : std::string(c.setup.law.id()) + "_" + c.regime) + ".csv";
    csv = out.add("--csv", csv_path);
  }
  if (c.rate_hz > 0)
    std::printf("crosscheck: the Simbody loop closes the continuous law; \"controller\" (%.6g Hz) is for simulate\n",
                c.rate_hz);
  if (c.plant_differs() || c.gyro.any())
    std::printf("crosscheck: the Simbody loop closes the law's own model; \"actuator\", \"gyro\" and \"model\" are for simulate and the campaigns\n");
  std::printf("scenario: %s\n          %s\n", terminal_text(scenario, kEchoPathChars).c_str(), describe(c).c_str());
  if (c.baseline) return crosscheck_baseline(c, out, json_file, csv, csv_path);
  std::optional<Divergence> diverged;
  CrosscheckResult r;
  try {
    r = refused_with_key(c, [&] { return crosscheck_on_simbody(c); });
    if (const auto bad = first_non_finite(r))
      diverged = Divergence{*bad, "the Simbody loop's " + *bad + " is not finite: the run did not stay finite", std::nullopt, 0, ""};
  } catch (const std::runtime_error& d) {
    diverged = Divergence{"loop", d.what(), std::nullopt, 0, ""};
  }
  if (diverged) {
    std::printf("crosscheck: %s: diverged (%s)\n", c.setup.law.id(), diverged->state.c_str());
    if (!csv.empty()) out.discard(csv_path);
    if (!json_file.empty()) write_json_file(json_file, divergence_json(c, *diverged));
    out.commit();
    return kCheckFailed;
  }
  std::printf("%-16s %-14s %-12s %-9s %-14s %-8s %s\n", "law", "equations", "regime", "error_deg",
              "max_mu_error", "steps", "wall_s");
  std::printf("%-16s %-14s %-12s %-9.1f %-14.3e %-8ld %.2f %s\n", r.law.c_str(), r.equations.c_str(),
              r.regime.c_str(), r.initial_error_deg, r.max_mu_error, r.steps, r.wall_s,
              r.passed() ? "" : "EXCEEDS TOLERANCE");
  if (!csv.empty()) write_csv(r, csv);
  if (!json_file.empty())
    write_json_file(json_file, {{"scenario", scenario},
                                {"cases", json::array({{{"law", r.law}, {"equations", r.equations},
                                                        {"reference_form", r.reference_form}, {"regime", r.regime},
                                                        {"initial_error_deg", r.initial_error_deg},
                                                        {"max_mu_error", r.max_mu_error},
                                                        {"max_mu_error_time", r.max_mu_error_time},
                                                        {"final_mu", r.final_mu}, {"duration_s", r.simulated_s},
                                                        {"wall_s", r.wall_s}, {"steps", r.steps},
                                                        {"tolerance", r.tolerance},
                                                        {"gain_structure", r.gain_structure}, {"gains", r.gain_values},
                                                        {"integrator", r.integrator},
                                                        {"status", r.passed() ? "ok" : "tolerance_exceeded"}}})}});
  out.commit();
  std::printf("crosscheck: %s (tolerance %.1e on max |mu_sim - mu_exact| over %.0f s)\n",
              r.passed() ? "every case within tolerance" : "FAILED", r.tolerance, r.simulated_s);
  return r.passed() ? kOk : kCheckFailed;
}

}  // namespace etalon::app
