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

std::vector<CrosscheckResult> run_crosscheck_cases(const CrosscheckScenario& scenario, const fs::path& dir,
                                                   std::string& script, const ProgressFactory& progress_to) {
  std::vector<CrosscheckResult> results;
  {
    Progress progress(progress_to, "report crosscheck", scenario.cases.size());
    const std::shared_ptr<const ProgramMotion> program = program_motion(scenario);
    for (const CrosscheckCase& c : scenario.cases) {
      progress.begin(std::string(c.law.id()) + " " + c.regime);
      results.push_back(run_crosscheck_case(scenario, c));
      const CrosscheckResult& r = results.back();
      const std::string name = safe_id("", r.law + "_" + r.regime);
      const std::string data = "data/" + name + ".dat";
      write_trace(trace_of(r), *program, c.law, name, dir / data);
      script += plot_script({{data, "Simbody"}}, "plots/" + name + ".svg",
                            r.law + " " + r.equations + ", " + r.regime + ", from " +
                                number("%.0f", r.initial_error_deg) + " deg",
                            c.law.inertial_error() ? "δω_X" : "Δω_X");
      progress.end(number("max |mu - mu_exact| %.3e", r.max_mu_error));
    }
  }
  return results;
}

bool crosscheck_html(std::ostream& h, const CrosscheckScenario& scenario, const std::vector<CrosscheckResult>& results) {
  bool ok = true;
  h << "<h2 id=\"crosscheck_section\">Cross-check on Simbody</h2>\n<p>" << results.size() << " cases, "
    << number("%.0f", scenario.duration) << " s each, tolerance " << number("%.1e", scenario.mu_tolerance)
    << " on max |&mu;<sub>sim</sub> &minus; &mu;<sub>exact</sub>|.</p>\n<table id=\"crosscheck\"><thead>"
       "<tr><th>law</th><th>equations</th><th>regime</th><th>initial error, deg</th><th>max |&mu;<sub>sim"
       "</sub> &minus; &mu;<sub>exact</sub>|</th><th>steps</th><th>verdict</th></tr></thead><tbody>\n";
  for (const CrosscheckResult& r : results) {
    ok = ok && r.passed();
    h << "<tr><td><a href=\"#" << url(safe_id("", r.law + "_" + r.regime)) << "\">" << html(r.law) << "</a></td><td>"
      << html(r.equations) << "</td><td>" << html(r.regime) << "</td><td>" << number("%.0f", r.initial_error_deg)
      << "</td><td>" << number("%.3e", r.max_mu_error) << "</td><td>" << r.steps << "</td><td"
      << (r.passed() ? ">within tolerance" : " class=\"bad\">EXCEEDS TOLERANCE") << "</td></tr>\n";
  }
  h << "</tbody></table>\n";
  for (const CrosscheckResult& r : results) {
    const std::string name = safe_id("", r.law + "_" + r.regime);
    h << "<h3 id=\"" << html(name) << "\">" << html(r.law + " " + r.equations + ", " + r.regime)
      << "</h3>\n<img src=\"" << html(url("plots/" + name + ".svg", true)) << "\" alt=\"" << html(name)
      << ": error angle, rate error, torque, deviation from the exact transient\">\n";
  }
  return ok;
}

}  // namespace etalon::report
