#include "report/campaign_comparison.hpp"

#include "report/gnuplot.hpp"
#include "report/page_text.hpp"
#include "etalon/runtime/scenario/case_scenario.hpp"
#include "verify/scenario_crosscheck.hpp"
#include "etalon/runtime/campaign/run_outcome.hpp"
#include "etalon/runtime/design/settling_time.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace etalon::report {

namespace fs = std::filesystem;

std::string campaign_law_legend(const RunSpec& l) {
  return l.baseline ? l.law_name() + " (baseline)" : l.law_name() + " " + l.law_equations();
}

std::vector<NominalFlight> fly_nominal(const CampaignFile& file, const std::string& id, const fs::path& dir,
                                       std::string& script) {
  const Campaign& campaign = file.campaign;
  // The nominal draw: no dispersion, so every stream is unused and the run is the file's own start.
  const RunDraw nominal = draw_run(campaign.seed, 0, Dispersions{}, nominal_run(campaign.laws.at(0)));
  std::vector<NominalFlight> out;
  std::ostringstream plot;
  plot << "reset\nset encoding utf8\nset terminal svg size 720,420 dynamic font 'sans,10'\n"
       << "set output " << gnuplot_file("plots/" + id + "_nominal.svg") << "\n"
       << "set title " << gnuplot_literal(id + ": the nominal start, φ(t) flown (solid) and predicted (dashed)")
       << " noenhanced\nset grid\nset key below noenhanced\nset xlabel 't, s'\nset ylabel 'φ, deg'\nset yrange [0:*]\nplot ";
  bool first = true;
  for (std::size_t l = 0; l < campaign.laws.size(); ++l) {
    NominalFlight n;
    n.figures = fly_run(campaign, l, nominal);
    const RunSpec& law = campaign.laws[l];
    try {
      const FlownRun run = fly(file.cases[l]);
      if (run.diverged) throw std::runtime_error(run.diverged->message);
      n.data = "data/" + id + "_nominal_" + std::to_string(l) + ".dat";
      std::ofstream f(dir / n.data);
      f << "# t phi_deg phi_predicted_deg  (" << id << " " << law.law_name() << ")\n";
      for (std::size_t k = 0; k < run.samples.size(); ++k) {
        const LoopSample& s = run.samples[k];
        const double phi = run.baseline ? run.phi_deg[k] : error_deg(s.lambda, file.cases[l].program->at(s.t).lambda);
        const double predicted =
            run.baseline ? run.predicted_phi_deg[k] : error_angle_deg(law.setup.law.error_variable(), run.exact_mu[k]);
        f << number("%.10e", s.t) << ' ' << number("%.10e", phi) << ' ' << number("%.10e", predicted) << '\n';
      }
      if (!f) throw std::runtime_error("cannot write '" + (dir / n.data).string() + "'");
      const std::string legend = gnuplot_literal(campaign_law_legend(law));
      plot << (first ? "" : ", ") << gnuplot_file(n.data) << " using 1:2 with lines lw 1.5 lc " << l + 1 << " title "
           << legend << ", " << gnuplot_file(n.data) << " using 1:3 with lines lw 1 dt 2 lc " << l + 1 << " notitle";
      first = false;
    } catch (const std::runtime_error& e) {  // a divergence at the nominal start is a finding
      n.data.clear();
      n.note = e.what();
    }
    out.push_back(std::move(n));
  }
  if (!first) script += plot.str() + "\nunset output\n";
  return out;
}

namespace {

std::string seconds(double x) { return std::isfinite(x) ? number("%.4g", x) : std::string("&infin;"); }

std::string percentile_text(const Percentiles& p, std::size_t level, const char* format) {
  if (p.count == 0) return "&ndash;";
  return std::isfinite(p.values[level]) ? number(format, p.values[level]) : std::string("&infin;");
}

}  // namespace

std::string comparison_html(const CampaignFile& file, const std::vector<LawSummary>& summaries,
                            const std::vector<NominalFlight>& nominal, const std::string& id) {
  const Campaign& campaign = file.campaign;
  std::ostringstream h;
  h << "<table id=\"" << html(id + "_comparison") << "\"><thead><tr><th>law</th><th>kind</th><th>prediction</th>"
       "<th>nominal: settling flown, s</th><th>nominal: settling predicted, s</th><th>nominal: max |&phi; &minus; "
       "&phi;<sub>pred</sub>|, deg</th><th>nominal: peak |U<sub>X</sub>|, N m</th><th>runs: settling p50 flown, s</th>"
       "<th>runs: settling p50 predicted, s</th><th>runs: max |&phi; &minus; &phi;<sub>pred</sub>| max, deg</th>"
       "<th>runs: peak |U<sub>X</sub>| p50 / p99, N m</th><th>runs: sign switches max</th></tr></thead><tbody>\n";
  for (std::size_t l = 0; l < campaign.laws.size(); ++l) {
    const RunSpec& law = campaign.laws[l];
    const LawSummary& s = summaries[l];
    const RunResult& n = nominal[l].figures;
    h << "<tr><td>" << html(law.law_name()) << "</td><td>"
      << (law.baseline ? "classical baseline, not proved" : "paper " + html(law.law_equations()) + ", proved") << "</td><td>"
      << (law.baseline ? "small-angle linearization (approximate)" : "exact transient of its reference form") << "</td>";
    if (n.flown())
      h << "<td>" << seconds(n.settling_time) << "</td><td>" << seconds(n.predicted_settling_time) << "</td><td>"
        << number("%.3g", n.max_phi_deviation_deg) << "</td><td>" << number("%.4g", n.peak_torque) << "</td>";
    else
      h << "<td colspan=\"4\" class=\"bad\">refused: " << html(n.message) << "</td>";
    h << "<td>" << percentile_text(s.settling_time, 0, "%.4g") << "</td><td>"
      << percentile_text(s.predicted_settling_time, 0, "%.4g") << "</td><td>"
      << percentile_text(s.max_phi_deviation_deg, 4, "%.3g") << "</td><td>" << percentile_text(s.peak_torque, 0, "%.4g")
      << " / " << percentile_text(s.peak_torque, 2, "%.4g") << "</td><td>"
      << (law.baseline ? percentile_text(s.sign_switches, 4, "%.0f") : std::string("&ndash;")) << "</td></tr>\n";
  }
  h << "</tbody></table>\n";
  std::string notes;
  for (std::size_t l = 0; l < nominal.size(); ++l)
    if (!nominal[l].note.empty()) notes += " " + html(campaign.laws[l].law_name()) + ": " + html(nominal[l].note) + ".";
  h << "<figure id=\"" << html(id + "_nominal") << "\"><img src=\"plots/" << html(id) << "_nominal.svg\" alt=\""
    << html(id) << "_nominal\"><figcaption>Every law from the nominal start: &phi;(t) flown (solid) and the law's own "
       "prediction (dashed): the exact transient for the paper's laws (the dashed line lies on the solid one), the "
       "small-angle linearization for the baselines. Settling is to " << number("%g", campaign.criteria.settle_deg)
    << "&deg;, the flown time by cubic Hermite interpolation between the loop's steps, the predicted one by bisection "
       "on the prediction." << notes << "</figcaption></figure>\n";
  return h.str();
}

}  // namespace etalon::report
