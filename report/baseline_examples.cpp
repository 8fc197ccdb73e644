#include "report/baseline_examples.hpp"

#include "report/page_text.hpp"

#include <sstream>
#include <stdexcept>

namespace etalon::report {

void fly_baseline_example(BaselineExample& e) {
  try {
    e.run = fly(e.c);
    if (e.run->diverged) {  // a divergence is the run's outcome
      e.failure = e.run->diverged->message;
      e.run.reset();
      return;
    }
    e.simbody = crosscheck_baseline_on_engine(e.c, Engine::simbody);
    e.mujoco = crosscheck_baseline_on_engine(e.c, Engine::mujoco);
  } catch (const std::invalid_argument&) {
    throw;
  } catch (const std::exception& x) {  // a divergence is the run's outcome
    e.failure = x.what();
  }
}

std::string baseline_examples_html(const std::vector<BaselineExample>& examples,
                                   const std::vector<std::string>& printable_paths) {
  std::ostringstream h;
  h << "<h3 id=\"baseline_examples\">Classical baselines (not proved)</h3>\n<p>Scenario files whose law is a "
       "classical baseline: flown by the runtime loop against its small-angle linearization (a prediction, not an "
       "exact transient) and on Simbody and MuJoCo against the runtime loop (within "
    << number("%.0e", baseline_crosscheck_tolerance_deg) << "&deg;). Settling to " << number("%g", baseline_settle_deg)
    << "&deg;.</p>\n<table id=\"baseline_examples_table\"><thead><tr><th>scenario</th><th>law</th>"
       "<th>final error, deg</th><th>max |U<sub>X</sub>|, N m</th><th>settling flown / linearized, s</th>"
       "<th>max |&phi; &minus; &phi;<sub>lin</sub>|, deg</th><th>sign switches</th><th>max |&phi;<sub>Simbody</sub> "
       "&minus; &phi;<sub>runtime</sub>|, deg</th><th>max |&phi;<sub>MuJoCo</sub> &minus; &phi;<sub>runtime</sub>|, "
       "deg</th><th>verdict</th></tr></thead><tbody>\n";
  for (std::size_t k = 0; k < examples.size(); ++k) {
    const BaselineExample& e = examples[k];
    h << "<tr><td>" << html(printable_paths[k]) << "</td><td>" << html(e.c.law_name()) << " (baseline)</td>";
    if (e.run && e.simbody && e.mujoco)
      h << "<td>" << number("%.3e", e.run->final_error_deg) << "</td><td>" << number("%.4g", e.run->max_torque)
        << "</td><td>" << number("%.4g", e.run->settling_time) << " / " << number("%.4g", e.run->predicted_settling_time)
        << "</td><td>" << number("%.3g", e.run->max_phi_deviation_deg) << "</td><td>" << e.run->sign_switches
        << "</td><td>" << number("%.3e", e.simbody->max_runtime_deviation_deg) << "</td><td>"
        << number("%.3e", e.mujoco->max_runtime_deviation_deg) << "</td><td"
        << (e.passed() ? ">both engines agree" : " class=\"bad\">EXCEEDS TOLERANCE") << "</td></tr>\n";
    else
      h << "<td colspan=\"8\" class=\"bad\">diverged: " << html(e.failure) << "</td></tr>\n";
  }
  h << "</tbody></table>\n";
  return h.str();
}

}  // namespace etalon::report
