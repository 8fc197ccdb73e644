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
// measured / predicted, or why there is none.
std::string ratio_cell(double measured, double predicted) {
  if (!std::isfinite(predicted)) return "&mdash;";
  if (predicted == 0) return "(predicted 0)";
  return number("%.4f", measured / predicted);
}

// The ratio at a sweep's point (NaN where there is none).
double point_ratio(const SweepPoint& p, bool own) {
  if (!p.run) return NAN;
  const double m = own ? p.own_measured : p.run->max_mu_error, q = own ? p.own_predicted : p.predicted;
  return std::isfinite(m) && std::isfinite(q) && q > 0 ? m / q : NAN;
}

}  // namespace

std::string sweeps_html(const SweepsRun& s) {
  std::ostringstream h;
  const Law& law = s.base.setup.law;
  const bool theory = s.theory_failure.empty();
  h << "<h2 id=\"flight\">The loop as flight has it</h2>\n<p>How far the plant's imperfections move the closed loop "
       "from its reference form: <code>" << html(printable(s.base_path)) << "</code> (" << html(law.id()) << " "
    << html(law.equations()) << ", a 179.99&deg; error and a 1 rad/s tumble) flown by the runtime loop (the "
       "OnboardController, as <code>etalon simulate</code>) with one imperfection at a time, every other as the file "
       "has it (100 Hz, an exact gyro, the plant the law's model), and judged by max |&mu; &minus; &mu;<sub>exact</sub>| "
       "over the run's solution against the exact transient of the law's reference form. Each run flies the file's "
    << number("%g", s.base.duration) << " s. The gyro's errors "
       "are drawn with the file's seed (" << s.base.gyro_seed << "); the bias lies along the fixed axis (1, &minus;2, 3)/&radic;14. "
       "The plant's inertia is (1 + &delta;) J, its principal moments scaled by (1 + &delta;) about the same axes, while the "
       "law keeps J. A run that diverged or threw is a row saying so and no point of its figure. The section took "
    << number("%.2f", s.cpu_s) << " s of CPU, of which the first-order predictions " << number("%.3f", s.theory_cpu_s)
    << " s and the torque-limit sweep's runs " << number("%.3f", s.limit_cpu_s) << " s.</p>\n";
  // The theory.
  h << "<p id=\"sweeps_theory\"><b>Against the first-order theory.</b> On any trajectory of body and controller the "
       "law's variable obeys &mu;&#776; = &minus;P &mu;&#775; &minus; Q &mu; + G (&omega;&#775;<sub>X</sub> &minus; "
       "&epsilon;<sub>X</sub>), G = &part;&mu;&#775;/&part;&omega;<sub>X</sub>: the law makes the reference form exact "
       "when the plant's acceleration is the law's &epsilon;<sub>X</sub>. An imperfection of size &epsilon; that moves "
       "the acceleration by &epsilon; a(t) therefore leaves &mu; &minus; &mu;<sub>exact</sub> = &epsilon; e(t) + "
       "O(&epsilon;<sup>2</sup>), where e obeys the reference form forced along the exact transient, "
       "e&#776; + p<sub>0</sub> e&#775; + q<sub>0</sub> e = G a, integrated by Boost.Odeint without flying the loop "
       "(<code>runtime/design/first_order_deviation.hpp</code>). The factors: the torque the controller forms at each "
       "sample and holds for dt differs from the continuous law's by &minus;(&tau; &minus; t<sub>k</sub>) U&#775;, whose "
       "mean &minus;(dt/2) U&#775; is first order in dt (&epsilon; = dt, a = &minus;&frac12;J<sup>&minus;1</sup>U&#775;); "
       "the inertia error (&epsilon; = &delta;, a = &minus;J<sup>&minus;1</sup>(U + M)); a constant gyro bias "
       "(&epsilon; = |b|: the law's gyroscopic term formed with the measured rate, and the controller's attitude drift "
       "&theta;&#775; = b &minus; &omega; &times; &theta;, which &mu;, taken at the body's own attitude, sees). "
       "D = max<sub>t</sub> |e(t)| is the sensitivity d max|&mu; &minus; &mu;<sub>exact</sub>|/d&epsilon; at "
       "&epsilon; &rarr; 0. The gyro's white noise is not in this theory (a per-sample forcing of the sampled loop, "
       "which the continuous forcing does not describe): its e(t) is the loop's own central difference at &sigma; = "
       "&plusmn;" << number("%g", s.noise_h) << " rad/s with the same noise sequence, a linearity check and not an "
       "independent prediction (a step of 1e-3 of the sweep's range: at 1e-9 rad/s the integrator's own noise, about "
       "1e-12 in &mu;, would be 1e-3 of the difference). Every run at 100 Hz also carries the held torque's first order, "
       "so its prediction is max<sub>t</sub> |dt e<sub>dt</sub>(t) + &epsilon; e(t)| (first order in both; at &epsilon; = 0 "
       "the 100 Hz run's own), and the factor's own part, max |&mu; &minus; &mu;<sub>&epsilon;=0</sub>| over the control "
       "steps, is set against &epsilon; D.</p>\n";
  if (!theory) {
    h << "<p class=\"bad\">No first-order prediction: " << html(printable(s.theory_failure)) << "</p>\n";
  } else {
    // Where it holds and where it breaks down, from the runs.
    h << "<p id=\"sweeps_holds\">Measured / predicted, ";
    double worst_own = 0, worst_all = 0;
    std::string worst_own_at, worst_all_at;
    for (const Sweep& w : s.sweeps) {
      if (w.id == "sweep_torque_limit") continue;
      h << w.factor_html << " (D = " << number("%.4g", w.D) << ", |e| largest at t = " << number("%.2f", w.D_time)
        << " s; " << w.theory_html << "): ";
      bool first = true;
      for (const SweepPoint& p : w.points) {
        const double r = point_ratio(p, w.own);
        if (!std::isfinite(r) || (w.own && p.epsilon == 0)) continue;
        h << (first ? "" : ", ") << number("%.4f", r) << " at " << html(p.label);
        first = false;
        const double all = point_ratio(p, false);
        if (w.own && std::abs(r - 1) > worst_own) worst_own = std::abs(r - 1), worst_own_at = w.factor_html + " at " + html(p.label);
        if (std::isfinite(all) && std::abs(all - 1) > worst_all)
          worst_all = std::abs(all - 1), worst_all_at = w.factor_html + " at " + html(p.label);
      }
      h << (w.own ? " (its own part); " : "; ");
    }
    h << "so the first order holds over these sweeps to " << number("%.2g", worst_own)
      << " for the factors' own parts (furthest from 1: " << worst_own_at << ") and to " << number("%.2g", worst_all)
      << " for the whole deviation (" << worst_all_at << "). A ratio leaves 1 with &epsilon;, as the next order does: "
         "the held torque's distance from 1 halves as dt does, the inertia error's grows with &delta;. The whole deviation's prediction is least accurate where the held torque's part and the factor's cancel in "
         "part (their maxima near the same time with opposite signs), the mixed term dt &middot; &epsilon;, second order, "
         "then not small against what is left. The bias's own part holds although the controller's attitude drifts by "
         "|b| t (0.1 rad in 100 s at 1e-3 rad/s): 0.1 rad is still a small angle.</p>\n";
    // The torque limit: the points below the threshold by their η = 1 − U_max/peak, the exponent
    // from the two nearest the threshold.
    std::vector<std::pair<double, double>> below;   // η, measured / predicted; and the measured values
    std::vector<std::pair<double, double>> measured_below;
    double above_max = 0;
    std::size_t above = 0;
    for (const Sweep& w : s.sweeps)
      if (w.id == "sweep_torque_limit")
        for (const SweepPoint& p : w.points) {
          if (!p.run) continue;
          const double eta = 1 - p.epsilon / s.peak_torque;
          if (eta > 0) {
            below.emplace_back(eta, point_ratio(p, false));
            measured_below.emplace_back(eta, p.run->max_mu_error);
          } else {
            above_max = std::max(above_max, p.run->max_mu_error), ++above;
          }
        }
    std::sort(below.begin(), below.end());
    std::sort(measured_below.begin(), measured_below.end());
    const bool at_start = s.peak_torque_time <= 1e-9 * std::max(1.0, s.saturated.duration);
    h << "<p id=\"sweeps_torque_theory\"><b>The torque limit</b> is not a small parameter: its first order is in the "
         "torque the limit removes, f(U) = limit(U) &minus; U (a = J<sup>&minus;1</sup> f), which vanishes identically "
         "while U<sub>max</sub> is above the exact transient's peak |U<sub>X</sub>| (<code>runtime/design/transient_peaks.hpp"
         "</code>: " << number("%.6g", s.peak_torque) << " N m at t = " << number("%.3f", s.peak_torque_time)
      << " s, <code>" << html(printable(s.saturated_path)) << "</code>'s start without its limit): the threshold. Above it "
         "there is no deviation at all: the " << above << " runs above it are off their reference form by at most "
      << number("%.1e", above_max) << ", the integrator's tolerance. Just below it, with &eta; = 1 &minus; "
         "U<sub>max</sub>/peak, the limit clips "
      << (at_start ? "from the start (the torque is largest at t = 0 and falls as the body turns) for a time &prop; &eta;"
                   : "around the peak for a time &prop; &radic;&eta;")
      << " by a torque &prop; &eta;, so the deviation grows as &eta;<sup>" << (at_start ? "2" : "3/2") << "</sup>";
    if (measured_below.size() >= 2 && measured_below[0].second > 0 && measured_below[1].second > 0)
      h << " (measured: exponent " << number("%.2f", std::log(measured_below[1].second / measured_below[0].second) /
                                                     std::log(measured_below[1].first / measured_below[0].first))
        << " between &eta; = " << number("%.3g", measured_below[0].first) << " and " << number("%.3g", measured_below[1].first) << ")";
    h << ". Measured / predicted ";
    for (std::size_t k = 0; k < below.size(); ++k)
      h << (k ? ", " : "") << number("%.4f", below[k].second) << " at &eta; = " << number("%.3g", below[k].first);
    h << ": the first order holds as &eta; &rarr; 0 and breaks down far below the threshold, where the clip holds for "
         "seconds and the loop leaves its transient (the file's own limit).</p>\n";
  }
  h << "<table id=\"sweeps_table\"><thead><tr><th>factor</th><th>value</th>"
       "<th>max |&mu; &minus; &mu;<sub>exact</sub>|</th><th>at t, s</th><th>final error, deg</th><th>max |U<sub>X</sub>|, "
       "N m</th><th>first-order prediction</th><th>measured / predicted</th><th>its own part: max |&mu; &minus; "
       "&mu;<sub>&epsilon;=0</sub>|</th><th>&epsilon; D</th><th>measured / predicted</th></tr></thead><tbody>\n";
  for (const Sweep& w : s.sweeps)
    for (const SweepPoint& p : w.points) {
      h << "<tr><td>" << w.factor_html << "</td><td>" << html(p.label) << "</td>";
      if (p.run) {
        h << "<td>" << number("%.3e", p.run->max_mu_error) << "</td><td>" << number("%.2f", p.run->max_mu_error_time)
          << "</td><td>" << number("%.3e", p.run->final_error_deg) << "</td><td>" << number("%.4g", p.run->max_torque) << "</td>";
        h << "<td>" << (std::isfinite(p.predicted) ? number("%.3e", p.predicted) : std::string("&mdash;"))
          << "</td><td class=\"ratio\">" << ratio_cell(p.run->max_mu_error, p.predicted) << "</td>";
        if (w.own)
          h << "<td>" << (std::isfinite(p.own_measured) ? number("%.3e", p.own_measured) : std::string("&mdash;"))
            << "</td><td>" << (std::isfinite(p.own_predicted) ? number("%.3e", p.own_predicted) : std::string("&mdash;"))
            << "</td><td class=\"ratio\">" << (p.epsilon == 0 ? std::string("&mdash;") : ratio_cell(p.own_measured, p.own_predicted))
            << "</td>";
        else
          h << "<td colspan=\"3\">the whole deviation (its &epsilon; = 0 is the exact transient)</td>";
      } else {
        h << "<td colspan=\"9\" class=\"bad\">" << html(printable(p.failure)) << "</td>";
      }
      h << "</tr>\n";
    }
  h << "</tbody></table>\n";
  for (const Sweep& w : s.sweeps) {
    std::size_t failed = 0;
    for (const SweepPoint& p : w.points) failed += p.run ? 0 : 1;
    h << "<figure id=\"" << html(w.id) << "\"><img src=\"" << html(url("plots/" + w.id + ".svg", true)) << "\" alt=\""
      << html(w.id) << "\"><figcaption>Max |&mu; &minus; &mu;<sub>exact</sub>| against the " << w.factor_html
      << ", measured and its first-order prediction"
      << (w.own ? std::string(", and the factor's own part beside &epsilon; D (D = ") + number("%.4g", w.D) + ")" : std::string())
      << (w.id == "sweep_torque_limit" ? std::string("; a prediction of 0 (above the threshold ") +
                                             number("%.4g", s.peak_torque) + " N m) is off the log axis"
                                       : std::string())
      << (failed ? ", " + std::to_string(failed) + " failed runs not plotted (see the table)" : std::string()) << ".</figcaption></figure>\n";
  }
  auto saturated = [](const SweepPoint& p) {
    return p.run ? number("%.1f s", p.run->saturated_time) + " of " + number("%g s", p.run->end_time) : html(printable(p.failure));
  };
  h << "<h3 id=\"sweep_slew_runs\">Saturated and unsaturated: the same start</h3>\n<p><code>" << html(printable(s.saturated_path))
    << "</code> and <code>" << html(printable(s.designed_path)) << "</code>: the same 170&deg; rest-to-rest slew on actuators "
       "limited to |U<sub>X</sub>| &le; 1 N m, the continuous law, each its file's duration.</p>\n"
       "<table id=\"sweeps_slew\"><thead><tr><th>file</th><th>gains</th><th>saturated time</th>"
       "<th>max |&mu; &minus; &mu;<sub>exact</sub>|</th><th>final error, deg</th><th>max |U<sub>X</sub>|, N m</th></tr></thead><tbody>\n";
  for (const auto& [path, c, p] : {std::make_tuple(&s.saturated_path, &s.saturated, &s.saturated_run),
                                   std::make_tuple(&s.designed_path, &s.designed, &s.designed_run)}) {
    h << "<tr><td>" << html(printable(*path)) << "</td><td>" << html(printable(c->setup.gains.describe())) << "</td>";
    if (p->run)
      h << "<td>" << number("%.1f s", p->run->saturated_time) << "</td><td>" << number("%.3e", p->run->max_mu_error)
        << "</td><td>" << number("%.3e", p->run->final_error_deg) << "</td><td>" << number("%.4g", p->run->max_torque) << "</td>";
    else
      h << "<td colspan=\"4\" class=\"bad\">" << html(printable(p->failure)) << "</td>";
    h << "</tr>\n";
  }
  h << "</tbody></table>\n<figure id=\"sweep_slew\"><img src=\"" << html(url("plots/sweep_slew.svg", true))
    << "\" alt=\"sweep_slew\"><figcaption>Error angle &phi;(t), log scale, of both runs: the critical gains saturated for "
    << saturated(s.saturated_run) << ", the designed gains for " << saturated(s.designed_run)
    << " (a failed run is not plotted).</figcaption></figure>\n";
  return h.str();
}

}  // namespace etalon::report
