#include "app/verbs/crosscheck_command.hpp"

#include "app/cli/cli_checks.hpp"
#include "app/cli/output_files.hpp"
#include "app/verbs/case_commands.hpp"
#include "app/verbs/crosscheck_output.hpp"
#include "etalon/runtime/scenario/scenario_envelope.hpp"
#include "verify/crosscheck.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace etalon::app {
namespace {
using nlohmann::json;

// The built-in cases' work before they run (scenario_envelope.hpp): --duration beyond the budget
// is refused naming it.
void require_builtin_budget(const CrosscheckScenario& scenario) {
  const auto program = program_motion(scenario);
  const double program_rate = program_peak_rate(*program, scenario.duration) +
                              std::max(std::abs(scenario.theta1.frequency), std::abs(scenario.theta2.frequency));
  const double body = (program->at(0).omega_z + scenario.initial_rate_error).norm();
  for (const CrosscheckCase& c : scenario.cases) {
    const double fastest = reference_rate(c.law, c.gains) + body + program_rate;
    require_within_budget(
        estimate_work(scenario.duration, scenario.output_interval, 0, fastest), scenario.duration, fastest,
        "--duration", "--duration", "--duration", [&](const std::string& key, const std::string& what) {
          throw std::invalid_argument("crosscheck " + std::string(c.law.id()) + " " + c.regime + ": option " + key +
                                      " " + what);
        });
  }
}

// The built-in cases (verify/crosscheck.hpp) on one engine.
int run_builtin_cases(CrosscheckScenario& scenario, Engine engine, OutputFiles& out, const std::string& json_file,
                      const std::vector<std::string>& csv_files, Verbosity verbosity) {
  json cases = json::array();
  bool ok = true;
  std::printf("%-16s %-14s %-12s %-9s %-14s %-8s %s\n", "law", "equations", "regime", "error_deg",
              "max_mu_error", "steps", "wall_s");
  Progress progress("crosscheck", scenario.cases.size(), verbosity);
  for (const auto& c : scenario.cases) {
    progress.begin(std::string(c.law.id()) + " " + c.regime);
    const CrosscheckResult r = run_crosscheck_case(scenario, c, engine);
    ok = ok && r.passed();
    char detail[160];
    std::snprintf(detail, sizeof detail, "max |mu - mu_exact| %.3e, %ld steps, %s", r.max_mu_error,
                  r.steps, r.passed() ? "within tolerance" : "EXCEEDS TOLERANCE");
    progress.end(detail);
    std::printf("%-16s %-14s %-12s %-9.1f %-14.3e %-8ld %.2f %s\n", r.law.c_str(), r.equations.c_str(),
                r.regime.c_str(), r.initial_error_deg, r.max_mu_error, r.steps, r.wall_s,
                r.passed() ? "" : "EXCEEDS TOLERANCE");
    cases.push_back(engine_json(r));
    if (!csv_files.empty()) write_csv(r, csv_files[cases.size() - 1]);
  }
  if (!json_file.empty()) write_json_file(json_file, {{"engine", to_string(engine)}, {"cases", cases}});
  out.commit();
  std::printf("crosscheck: %s on %s (tolerance %.1e on max |mu_sim - mu_exact| over %.0f s)\n",
              ok ? "every case within tolerance" : "FAILED", engine == Engine::mujoco ? "MuJoCo" : "Simbody",
              scenario.mu_tolerance, scenario.duration);
  return ok ? 0 : 1;
}

// The built-in cases on the runtime loop and both engines (verify/every_engine.hpp).
int run_builtin_cases_everywhere(CrosscheckScenario& scenario, OutputFiles& out, const std::string& json_file,
                                 const std::vector<std::string>& csv_files, Verbosity verbosity) {
  json cases = json::array();
  bool ok = true;
  print_every_engine_header();
  Progress progress("crosscheck", scenario.cases.size(), verbosity);
  for (std::size_t i = 0; i < scenario.cases.size(); ++i) {
    const CrosscheckCase& c = scenario.cases[i];
    progress.begin(std::string(c.law.id()) + " " + c.regime);
    const EveryEngineCrosscheck r = crosscheck_every_engine(scenario, c);
    ok = ok && r.passed();
    char detail[200];
    std::snprintf(detail, sizeof detail, "runtime %.3e, Simbody %.3e, MuJoCo %.3e, Simbody vs MuJoCo %.3e, %s",
                  r.runtime.max_mu_error, r.simbody.max_mu_error, r.mujoco.max_mu_error, r.agreement.max_mu_difference,
                  r.passed() ? "within tolerance" : "EXCEEDS TOLERANCE");
    progress.end(detail);
    print_every_engine_line(r);
    cases.push_back(every_engine_json(r));
    if (!csv_files.empty()) {
      write_csv(r.simbody, csv_files[2 * i]);
      write_csv(r.mujoco, csv_files[2 * i + 1]);
    }
  }
  if (!json_file.empty()) write_json_file(json_file, {{"engine", "all"}, {"cases", cases}});
  out.commit();
  std::printf("crosscheck: %s on the runtime loop, Simbody and MuJoCo (tolerance %.1e on max |mu - mu_exact| over "
              "%.0f s, and on Simbody against MuJoCo at the rows)\n",
              ok ? "every case within tolerance" : "FAILED", scenario.mu_tolerance, scenario.duration);
  return ok ? 0 : 1;
}

int run_builtin(const CrosscheckOptions& o, Verbosity verbosity) {
  const EngineChoice choice = engine_choice(o.engine);
  CrosscheckScenario scenario = default_scenario();
  if (o.duration > 0) scenario.duration = o.duration;
  scenario.cases = cases_of(scenario, o.laws);   // --law: an unknown law is std::invalid_argument (exit 2)
  require_builtin_budget(scenario);
  if (choice.all || choice.engine == Engine::mujoco)
    for (const CrosscheckCase& c : scenario.cases) require_mujoco_budget(scenario, c);
  OutputFiles out;
  const std::string json_file = o.json_option->count() ? out.add("--json", o.json) : "";
  std::vector<std::string> csv_files;
  if (o.csv_option->count()) {
    out.directory("--csv", o.csv);
    for (const auto& c : scenario.cases) {
      const std::string stem = o.csv + "/" + c.law.id() + "_" + c.regime;
      if (!choice.all) {
        csv_files.push_back(out.add("--csv", stem + ".csv"));
        continue;
      }
      for (Engine e : engines()) csv_files.push_back(out.add("--csv", stem + "_" + to_string(e) + ".csv"));
    }
  }
  if (choice.all) return run_builtin_cases_everywhere(scenario, out, json_file, csv_files, verbosity);
  return run_builtin_cases(scenario, choice.engine, out, json_file, csv_files, verbosity);
}

}  // namespace

CLI::App* add_crosscheck_command(CLI::App& app, CrosscheckOptions& o) {
  CLI::App* crosscheck =
      app.add_subcommand("crosscheck", "close the loop on Simbody or MuJoCo, compare with exact transients");
  crosscheck->add_option("--engine", o.engine, "simbody (default), mujoco, or all: the runtime loop and both engines")
      ->check(CLI::IsMember({"simbody", "mujoco", "all"}));
  crosscheck->add_option("--law", o.laws, "only this law's cases, by id or equations (repeatable; default every law)");
  o.json_option = crosscheck->add_option("--json", o.json, "write the summary as JSON");
  o.csv_option = crosscheck->add_option("--csv", o.csv, "write one CSV per case into this directory");
  crosscheck->add_option("--duration", o.duration, "simulated seconds per case (default 300)")->check(duration_check());
  crosscheck->add_option("scenario", o.scenario, "scenario file (docs/scenario.md)");
  return crosscheck;
}

int run_crosscheck(const CrosscheckOptions& o, Verbosity verbosity) {
  if (!o.scenario.empty()) {
    if (!o.laws.empty())
      throw std::invalid_argument("crosscheck: --law selects built-in cases; a scenario file names its own law");
    return crosscheck_case(o.scenario, o.json, o.json_option->count() > 0, o.csv, o.csv_option->count() > 0,
                           o.duration, o.engine);
  }
  return run_builtin(o, verbosity);
}

}  // namespace etalon::app
