#include "app/verbs/case_commands.hpp"

#include "verify/scenario_crosscheck.hpp"
#include "etalon/runtime/scenario/case_scenario.hpp"
#include "etalon/runtime/scenario/flight_record.hpp"
#include "app/cli/cli_checks.hpp"
#include "app/cli/exit_status.hpp"
#include "app/cli/output_files.hpp"
#include "etalon/runtime/scenario/echoed_text.hpp"
#include "etalon/runtime/flight/controller_divergence.hpp"
#include "etalon/runtime/flight/quaternion.hpp"
#include "verify/crosscheck.hpp"
#include "app/verbs/crosscheck_output.hpp"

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

// The inputs of a case's run, which no output may overwrite.
void declare_inputs(OutputFiles& out, const ScenarioCase& c) {
  out.input("scenario file", c.path);
  if (!c.spec.stream_csv.empty()) out.input("tracking stream (program.csv)", c.spec.stream_csv);
}

// Runs `run`, turning the runtime's refusal into one naming the file and the key.
template <class F>
auto refused_with_key(const ScenarioCase& c, F&& run) -> decltype(run()) {
  try {
    return run();
  } catch (const std::invalid_argument& e) {
    refused_during_run(c, e.what());
  }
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
  const FlownRun run = fly_case(c);
  // The record is the library's (flight_record.hpp), the one etalon.fly gives in Python.
  const json record = flight_record_json(c, run);
  if (const std::optional<RunDivergence> diverged = reported_divergence(run)) {   // the summary says so; no CSV is written
    std::fprintf(stderr, "simulate: %s\n", terminal_text(diverged->message, 400).c_str());
    std::printf("simulate: %s: diverged (%s", law.c_str(), diverged->state.c_str());
    if (diverged->value && std::isfinite(*diverged->value)) std::printf(" = %.6g", *diverged->value);
    std::printf(" at t = %.6g s)", diverged->time);
    if (!diverged->likely_cause.empty()) std::printf("; likely cause: %s", diverged->likely_cause.c_str());
    std::printf("\n");
    if (!csv.empty()) out.discard(o.csv);
    if (!json_file.empty()) write_json_file(json_file, record);
    out.commit();
    return kCheckFailed;
  }
  if (!csv.empty()) write_samples_csv(run, csv);
  if (!json_file.empty()) write_json_file(json_file, record);
  const char* saturated_note = "";
  const std::string saturated = ", saturated " + format_number(run.saturated_time) + " s";
  if (c.setup.plant.actuator.limits_torque() || c.setup.plant.actuator.limits_rate()) saturated_note = saturated.c_str();
  if (c.baseline) {
    std::printf("simulate: %s (classical baseline, not in the paper, not proved), %.0f s, final error %.3e deg, "
                "max |U_X| %.4g N m, settling to %g deg %.4g s (linearized prediction %.4g s), "
                "max |phi - phi_lin| %.3g deg, %d sign switches%s: ok\n",
                law.c_str(), run.end_time, run.final_error_deg, run.max_torque, baseline_settle_deg, settled_time(run),
                run.predicted_settling_time, run.max_phi_deviation_deg, run.sign_switches, saturated_note);
    out.commit();
    return kOk;
  }
  const bool ok = run.passed(c.mu_tolerance);
  std::printf("simulate: %s, %.0f s, final error %.3e deg, max |U_X| %.4g N m, max |mu - mu_exact| %.3e "
              "(tolerance %.1e)%s: %s\n",
              law.c_str(), run.end_time, run.final_error_deg, run.max_torque, run.max_mu_error, c.mu_tolerance,
              saturated_note, ok ? "ok" : "tolerance_exceeded");
  out.commit();
  return ok ? kOk : kCheckFailed;
}

}  // namespace

void write_samples_csv(const FlownRun& run, const std::string& p) {
  const SampleColumns c = sample_columns(run);   // the columns etalon.fly gives in Python
  write_text_file(p, [&](std::FILE* f) {
    for (std::size_t i = 0; i < c.names.size(); ++i) std::fprintf(f, "%s%s", i ? "," : "", c.names[i].c_str());
    std::fputc('\n', f);
    const std::size_t rows = c.values.empty() ? 0 : c.values.front().size();
    for (std::size_t k = 0; k < rows; ++k) {
      // %.17g: every double read back exactly (a baseline's integer sign prints as -1, 0, 1).
      for (std::size_t i = 0; i < c.values.size(); ++i) std::fprintf(f, i ? ",%.17g" : "%.17g", c.values[i][k]);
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
    std::fprintf(f, "t,q0,q1,q2,q3,w1,w2,w3,phi_%s_deg,phi_runtime_deg,phi_lin_deg,u1,u2,u3\n", r.engine.c_str());
    for (const BaselineCrosscheck::Row& x : r.rows) {
      std::fprintf(f, "%.17g", x.t);
      for (int i = 0; i < 4; ++i) std::fprintf(f, ",%.17g", x.q[i]);
      for (int i = 0; i < 3; ++i) std::fprintf(f, ",%.17g", x.w[i]);
      std::fprintf(f, ",%.17g,%.17g,%.17g", x.phi_engine_deg, x.phi_runtime_deg, x.phi_lin_deg);
      for (int i = 0; i < 3; ++i) std::fprintf(f, ",%.17g", x.u[i]);
      std::fputc('\n', f);
    }
  });
}

const char* engine_title(const std::string& engine) { return engine == "mujoco" ? "MuJoCo" : "Simbody"; }

json baseline_engine_json(const BaselineCrosscheck& r) {
  return {{"engine", r.engine}, {"initial_error_deg", r.rows.front().phi_engine_deg},
          {"max_runtime_deviation_deg", r.max_runtime_deviation_deg}, {"rows_compared", r.rows_compared},
          {"max_phi_deviation_deg", r.max_phi_deviation_deg}, {"wall_s", r.wall_s}, {"steps", r.steps},
          {"tolerance_deg", r.tolerance_deg}, {"status", r.passed() ? "ok" : "tolerance_exceeded"}};
}

// The file's outputs: the JSON, and the CSV of each engine flown (one: "<stem>.csv"; both:
// "<stem>_simbody.csv", "<stem>_mujoco.csv").
struct CaseOutputs {
  std::string json_file;
  std::vector<std::string> csv;   // per engine flown, in engines() order
};

// A baseline on one engine or both: each checked against the runtime loop (and both against each
// other), set beside its linearized prediction.
int crosscheck_baseline(const ScenarioCase& c, OutputFiles& out, const CaseOutputs& files, const EngineChoice& choice) {
  std::vector<BaselineCrosscheck> runs;
  double engine_deviation = 0;
  std::size_t engine_rows = 0;
  try {
    refused_with_key(c, [&] {
      if (choice.all) {
        const BaselineEveryEngine both = crosscheck_baseline_every_engine(c);
        runs = {both.simbody, both.mujoco};
        engine_deviation = both.max_engine_deviation_deg;
        engine_rows = both.rows;
      } else {
        runs = {crosscheck_baseline_on_engine(c, choice.engine)};
      }
      return 0;
    });
  } catch (const std::runtime_error& d) {
    std::printf("crosscheck: %s: diverged (%s)\n", c.law_name().c_str(), d.what());
    for (const std::string& p : files.csv) out.discard(p);
    if (!files.json_file.empty())
      write_json_file(files.json_file, divergence_json(c, RunDivergence{"loop", std::nullopt, 0, d.what(), ""}));
    out.commit();
    return kCheckFailed;
  }
  bool ok = engine_deviation <= baseline_crosscheck_tolerance_deg;
  std::printf("%-30s %-8s %-10s %-22s %-20s %-8s %s\n", "law", "engine", "error_deg", "max|phi_en-phi_rt|_deg",
              "max|phi-phi_lin|_deg", "steps", "wall_s");
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const BaselineCrosscheck& r = runs[i];
    ok = ok && r.passed();
    std::printf("%-30s %-8s %-10.1f %-22.3e %-20.3g %-8ld %.2f %s\n", c.law_name().c_str(), r.engine.c_str(),
                r.rows.front().phi_engine_deg, r.max_runtime_deviation_deg, r.max_phi_deviation_deg, r.steps, r.wall_s,
                r.passed() ? "" : "EXCEEDS TOLERANCE");
    if (!files.csv.empty()) write_baseline_crosscheck_csv(r, files.csv[i]);
  }
  if (choice.all)
    std::printf("Simbody against MuJoCo: max |phi_sb - phi_mj| %.3e deg at %zu rows\n", engine_deviation, engine_rows);
  if (!files.json_file.empty()) {
    json row = {{"law", c.law_name()}, {"equations", c.law_equations()}, {"baseline", true},
                {"reference_form", nullptr},
                {"compared_with", "the runtime loop (check) and the small-angle "
                                  "linearization (figure, not an exact transient)"},
                {"duration_s", c.duration}, {"status", ok ? "ok" : "tolerance_exceeded"}};
    if (choice.all) {
      for (const BaselineCrosscheck& r : runs) row[r.engine] = baseline_engine_json(r);
      row["simbody_vs_mujoco"] = {{"rows", engine_rows}, {"max_phi_difference_deg", engine_deviation},
                                  {"tolerance_deg", baseline_crosscheck_tolerance_deg}};
    } else {
      row.update(baseline_engine_json(runs.front()));
      row["status"] = ok ? "ok" : "tolerance_exceeded";
    }
    write_json_file(files.json_file, {{"scenario", c.path}, {"engine", choice.all ? "all" : to_string(choice.engine)},
                                      {"cases", json::array({row})}});
  }
  out.commit();
  std::printf("crosscheck: %s (classical baseline, not proved: %s against the runtime loop within %.1e deg at "
              "%zu rows; the linearized prediction is a figure)\n",
              ok ? "within tolerance" : "FAILED", choice.all ? "Simbody and MuJoCo" : engine_title(runs.front().engine),
              baseline_crosscheck_tolerance_deg, runs.front().rows_compared);
  return ok ? kOk : kCheckFailed;
}

void print_case_header() {
  std::printf("%-16s %-14s %-12s %-9s %-14s %-8s %s\n", "law", "equations", "regime", "error_deg", "max_mu_error",
              "steps", "wall_s");
}

}  // namespace

int crosscheck_case(const std::string& scenario, const std::string& json_path, bool has_json,
                    const std::string& csv_dir, bool has_csv, double duration, const std::string& engine) {
  const EngineChoice choice = engine_choice(engine);
  const ScenarioCase c = load_case(scenario, duration);
  if (choice.all || choice.engine == Engine::mujoco) refused_with_key(c, [&] { require_mujoco_budget(c); return 0; });
  OutputFiles out;
  declare_inputs(out, c);
  CaseOutputs files;
  files.json_file = has_json ? out.add("--json", json_path) : "";
  if (has_csv) {
    out.directory("--csv", csv_dir);
    // "baseline_quaternion_pd.csv" for a baseline (no ':' in a file name).
    const std::string stem =
        csv_dir + "/" + (c.baseline ? "baseline_" + c.baseline->id : std::string(c.setup.law.id()) + "_" + c.regime);
    if (!choice.all)
      files.csv.push_back(out.add("--csv", stem + ".csv"));
    else
      for (Engine e : engines()) files.csv.push_back(out.add("--csv", stem + "_" + to_string(e) + ".csv"));
  }
  const char* loops = choice.all ? "the engine loops close" : choice.engine == Engine::mujoco ? "the MuJoCo loop closes"
                                                                                           : "the Simbody loop closes";
  if (c.rate_hz > 0)
    std::printf("crosscheck: %s the continuous law; \"controller\" (%.6g Hz) is for simulate\n", loops, c.rate_hz);
  if (c.plant_differs() || c.gyro.any())
    std::printf("crosscheck: %s the law's own model; \"actuator\", \"gyro\" and \"model\" are for simulate and the campaigns\n",
                loops);
  std::printf("scenario: %s\n          %s\n", terminal_text(scenario, kEchoPathChars).c_str(), describe(c).c_str());
  if (c.baseline) return crosscheck_baseline(c, out, files, choice);
  std::optional<RunDivergence> diverged;
  std::vector<CrosscheckResult> runs;
  std::optional<EveryEngineCrosscheck> everywhere;
  try {
    refused_with_key(c, [&] {
      if (choice.all) {
        everywhere = crosscheck_every_engine(c);
        runs = {everywhere->simbody, everywhere->mujoco};
      } else {
        runs = {crosscheck_on_engine(c, choice.engine)};
      }
      return 0;
    });
    for (const CrosscheckResult& r : runs)
      if (const auto bad = first_non_finite(r))
        diverged = RunDivergence{*bad, std::nullopt, 0,
                                 std::string("the ") + engine_title(r.engine) + " loop's " + *bad +
                                     " is not finite: the run did not stay finite",
                                 ""};
    if (everywhere && !everywhere->runtime.divergence.empty())
      diverged = RunDivergence{"loop", std::nullopt, 0, "the runtime loop: " + everywhere->runtime.divergence, ""};
  } catch (const std::runtime_error& d) {
    diverged = RunDivergence{"loop", std::nullopt, 0, d.what(), ""};
  }
  if (diverged) {
    std::printf("crosscheck: %s: diverged (%s)\n", c.setup.law.id(), diverged->state.c_str());
    for (const std::string& p : files.csv) out.discard(p);
    if (!files.json_file.empty()) write_json_file(files.json_file, divergence_json(c, *diverged));
    out.commit();
    return kCheckFailed;
  }
  bool ok = true;
  if (everywhere) {
    print_every_engine_header();
    print_every_engine_line(*everywhere);
    ok = everywhere->passed();
  } else {
    print_case_header();
    const CrosscheckResult& r = runs.front();
    std::printf("%-16s %-14s %-12s %-9.1f %-14.3e %-8ld %.2f %s\n", r.law.c_str(), r.equations.c_str(),
                r.regime.c_str(), r.initial_error_deg, r.max_mu_error, r.steps, r.wall_s,
                r.passed() ? "" : "EXCEEDS TOLERANCE");
    ok = r.passed();
  }
  for (std::size_t i = 0; i < files.csv.size(); ++i) write_csv(runs[i], files.csv[i]);
  if (!files.json_file.empty())
    write_json_file(files.json_file, {{"scenario", scenario}, {"engine", choice.all ? "all" : to_string(choice.engine)},
                                      {"cases", json::array({everywhere ? every_engine_json(*everywhere)
                                                                        : engine_json(runs.front())})}});
  out.commit();
  const CrosscheckResult& r = runs.front();
  if (everywhere)
    std::printf("crosscheck: %s on the runtime loop, Simbody and MuJoCo (tolerance %.1e on max |mu - mu_exact| over "
                "%.0f s, and on Simbody against MuJoCo at the rows)\n",
                ok ? "every case within tolerance" : "FAILED", r.tolerance, r.simulated_s);
  else
    std::printf("crosscheck: %s on %s (tolerance %.1e on max |mu_sim - mu_exact| over %.0f s)\n",
                ok ? "every case within tolerance" : "FAILED", engine_title(r.engine), r.tolerance, r.simulated_s);
  return ok ? kOk : kCheckFailed;
}

}  // namespace etalon::app
