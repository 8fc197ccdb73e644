#include "report/report_sections.hpp"

#include "report/page_text.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace etalon::report {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;
}  // namespace

std::vector<CrosscheckCaseRun> run_crosscheck_cases(const CrosscheckScenario& scenario, const fs::path& dir,
                                                    std::string& script, const ProgressFactory& progress_to) {
  std::vector<CrosscheckCaseRun> results;
  {
    Progress progress(progress_to, "report crosscheck", scenario.cases.size());
    const std::shared_ptr<const ProgramMotion> program = program_motion(scenario);
    for (const CrosscheckCase& c : scenario.cases) {
      progress.begin(std::string(c.law.id()) + " " + c.regime);
      CrosscheckCaseRun run;
      run.simbody = run_crosscheck_case(scenario, c, Engine::simbody);
      run.mujoco = run_crosscheck_case(scenario, c, Engine::mujoco);
      run.agreement = compare_engines(run.simbody, run.mujoco);
      results.push_back(std::move(run));
      const CrosscheckResult& r = results.back().simbody;
      const std::string name = safe_id("", r.law + "_" + r.regime);
      const std::string simbody = "data/" + name + ".dat", mujoco = "data/" + name + "_mujoco.dat";
      write_trace(trace_of(r), *program, c.law, name, dir / simbody);
      write_trace(trace_of(results.back().mujoco), *program, c.law, name + " MuJoCo", dir / mujoco);
      script += plot_script({{simbody, "Simbody"}, {mujoco, "MuJoCo"}}, "plots/" + name + ".svg",
                            r.law + " " + r.equations + ", " + r.regime + ", from " +
                                number("%.0f", r.initial_error_deg) + " deg",
                            c.law.inertial_error() ? "δω_X" : "Δω_X");
      progress.end(number("max |mu - mu_exact| Simbody %.3e, ", r.max_mu_error) +
                   number("MuJoCo %.3e", results.back().mujoco.max_mu_error));
    }
  }
  return results;
}

bool crosscheck_html(std::ostream& h, const CrosscheckScenario& scenario, const std::vector<CrosscheckCaseRun>& results) {
  bool ok = true;
  h << "<h2 id=\"crosscheck_section\">Cross-check on Simbody and MuJoCo</h2>\n<p>" << results.size() << " cases, "
    << number("%.0f", scenario.duration) << " s each, on two rigid-body engines (Simbody's RungeKuttaMerson at "
    << number("%.0e", scenario.accuracy) << ", MuJoCo's RK4 at " << number("%g", scenario.timestep)
    << " s), tolerance " << number("%.1e", scenario.mu_tolerance)
    << " on max |&mu;<sub>sim</sub> &minus; &mu;<sub>exact</sub>| over every step, and on the engines' "
       "difference in &mu;, &lambda; and &omega;<sub>X</sub> at the rows (docs/crosscheck.md).</p>\n"
       "<table id=\"crosscheck\"><thead>"
       "<tr><th>law</th><th>equations</th><th>regime</th><th>initial error, deg</th><th>max |&mu;<sub>sim"
       "</sub> &minus; &mu;<sub>exact</sub>| Simbody</th><th>MuJoCo</th><th>max |&mu;<sub>Simbody</sub> &minus; "
       "&mu;<sub>MuJoCo</sub>|</th><th>steps Simbody / MuJoCo</th><th>verdict</th></tr></thead><tbody>\n";
  for (const CrosscheckCaseRun& run : results) {
    const CrosscheckResult& r = run.simbody;
    ok = ok && run.passed();
    h << "<tr><td><a href=\"#" << url(safe_id("", r.law + "_" + r.regime)) << "\">" << html(r.law) << "</a></td><td>"
      << html(r.equations) << "</td><td>" << html(r.regime) << "</td><td>" << number("%.0f", r.initial_error_deg)
      << "</td><td>" << number("%.3e", r.max_mu_error) << "</td><td>" << number("%.3e", run.mujoco.max_mu_error)
      << "</td><td>" << number("%.3e", run.agreement.max_mu_difference) << "</td><td>" << r.steps << " / "
      << run.mujoco.steps << "</td><td"
      << (run.passed() ? ">within tolerance" : " class=\"bad\">EXCEEDS TOLERANCE") << "</td></tr>\n";
  }
  h << "</tbody></table>\n";
  for (const CrosscheckCaseRun& run : results) {
    const CrosscheckResult& r = run.simbody;
    const std::string name = safe_id("", r.law + "_" + r.regime);
    h << "<h3 id=\"" << html(name) << "\">" << html(r.law + " " + r.equations + ", " + r.regime)
      << "</h3>\n<img src=\"" << html(url("plots/" + name + ".svg", true)) << "\" alt=\"" << html(name)
      << ": error angle, rate error, torque, deviation from the exact transient, Simbody and MuJoCo\">\n";
  }
  return ok;
}

}  // namespace etalon::report
