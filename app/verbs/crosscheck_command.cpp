#include "app/verbs/crosscheck_command.hpp"

#include "app/cli/cli_checks.hpp"
#include "app/cli/output_files.hpp"
#include "app/verbs/case_commands.hpp"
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

// The built-in cases (verify/crosscheck.hpp).
int run_builtin_cases(const std::vector<std::string>& laws, const std::string& json_path, bool has_json,
                      const std::string& csv_dir, bool has_csv, double duration, Verbosity verbosity) {
  CrosscheckScenario scenario = default_scenario();
  if (duration > 0) scenario.duration = duration;
  scenario.cases = cases_of(scenario, laws);   // --law: an unknown law is std::invalid_argument (exit 2)
  require_builtin_budget(scenario);
  OutputFiles out;
  const std::string json_file = has_json ? out.add("--json", json_path) : "";
  std::vector<std::string> csv_files;
  if (has_csv) {
    out.directory("--csv", csv_dir);
    for (const auto& c : scenario.cases)
      csv_files.push_back(out.add("--csv", csv_dir + "/" + c.law.id() + "_" + c.regime + ".csv"));
  }
  json cases = json::array();
  bool ok = true;
  std::printf("%-16s %-14s %-12s %-9s %-14s %-8s %s\n", "law", "equations", "regime", "error_deg",
              "max_mu_error", "steps", "wall_s");
  Progress progress("crosscheck", scenario.cases.size(), verbosity);
  for (const auto& c : scenario.cases) {
    progress.begin(std::string(c.law.id()) + " " + c.regime);
    const CrosscheckResult r = run_crosscheck_case(scenario, c);
    ok = ok && r.passed();
    char detail[160];
    std::snprintf(detail, sizeof detail, "max |mu - mu_exact| %.3e, %ld steps, %s", r.max_mu_error,
                  r.steps, r.passed() ? "within tolerance" : "EXCEEDS TOLERANCE");
    progress.end(detail);
    std::printf("%-16s %-14s %-12s %-9.1f %-14.3e %-8ld %.2f %s\n", r.law.c_str(), r.equations.c_str(),
                r.regime.c_str(), r.initial_error_deg, r.max_mu_error, r.steps, r.wall_s,
                r.passed() ? "" : "EXCEEDS TOLERANCE");
    json row = {{"law", r.law}, {"equations", r.equations}, {"reference_form", r.reference_form},
                {"regime", r.regime}, {"initial_error_deg", r.initial_error_deg},
                {"max_mu_error", r.max_mu_error},
                {"duration_s", r.simulated_s},   // simulated seconds
                {"wall_s", r.wall_s}, {"steps", r.steps}, {"tolerance", r.tolerance},
                {"gain_structure", r.gain_structure}, {"gains", r.gain_values},
                {"integrator", r.integrator}};
    if (r.gain_structure == "scalar") row["p0"] = r.gain_values.at(0), row["q0"] = r.gain_values.at(1);
    cases.push_back(row);
    if (has_csv) write_csv(r, csv_files[cases.size() - 1]);
  }
  if (has_json) write_json_file(json_file, {{"cases", cases}});
  out.commit();
  std::printf("crosscheck: %s (tolerance %.1e on max |mu_sim - mu_exact| over %.0f s)\n",
              ok ? "every case within tolerance" : "FAILED", scenario.mu_tolerance, scenario.duration);
  return ok ? 0 : 1;
}

}  // namespace

CLI::App* add_crosscheck_command(CLI::App& app, CrosscheckOptions& o) {
  CLI::App* crosscheck = app.add_subcommand("crosscheck", "close the loop on Simbody, compare with exact transients");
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
                           o.duration);
  }
  return run_builtin_cases(o.laws, o.json, o.json_option->count() > 0, o.csv, o.csv_option->count() > 0,
                           o.duration, verbosity);
}

}  // namespace etalon::app
