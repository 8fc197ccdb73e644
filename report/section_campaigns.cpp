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
// A histogram of each law's values over common bins: `bins` equal bins between the smallest and
// the largest value of all laws (log-spaced when `log`: every value positive). No value at all:
// the bins of [0, 1] (log: [1e-16, 1]), empty.
struct Histogram {
  std::vector<double> edges;                       // bins + 1
  std::vector<std::vector<std::uint64_t>> counts;  // [law][bin]
};

Histogram histogram(const std::vector<std::vector<double>>& by_law, bool log, std::size_t bins = 30) {
  double lo = INFINITY, hi = -INFINITY;
  for (const auto& values : by_law)
    for (double x : values) lo = std::min(lo, x), hi = std::max(hi, x);
  if (!(lo <= hi)) {
    lo = log ? 1e-16 : 0;
    hi = 1;
  } else if (!(lo < hi)) {
    if (log) lo /= 2, hi *= 2;
    else if (lo == 0) hi = 1;
    else lo -= 0.05 * std::abs(lo), hi += 0.05 * std::abs(hi);
  }
  const double a = log ? std::log10(lo) : lo, b = log ? std::log10(hi) : hi;
  Histogram h;
  for (std::size_t k = 0; k <= bins; ++k) {
    const double e = a + (b - a) * static_cast<double>(k) / static_cast<double>(bins);
    h.edges.push_back(log ? std::pow(10.0, e) : e);
  }
  h.edges.front() = lo, h.edges.back() = hi;
  for (const auto& values : by_law) {
    std::vector<std::uint64_t> c(bins, 0);
    for (double x : values) {
      const double u = ((log ? std::log10(x) : x) - a) / (b - a) * static_cast<double>(bins);
      c[std::min(bins - 1, static_cast<std::size_t>(std::max(0.0, std::floor(u))))]++;
    }
    h.counts.push_back(c);
  }
  return h;
}

// The histogram as gnuplot's `steps` draw it, one column per law: x, then the count of each law
// (from 0 up at the first edge, back to 0 at the last).
void write_histogram(const Histogram& h, const std::string& id, const fs::path& path) {
  std::ofstream out(path);
  out << "# x count_per_law  (" << id << ")\n";
  const std::size_t bins = h.edges.size() - 1;
  auto row = [&](double x, std::size_t bin, bool zero) {
    out << number("%.10e", x);
    for (const auto& c : h.counts) out << ' ' << (zero ? 0 : c[bin]);
    out << '\n';
  };
  row(h.edges.front(), 0, true);
  for (std::size_t k = 0; k < bins; ++k) row(h.edges[k], k, false);
  row(h.edges.back(), 0, true);
  if (!out) throw std::runtime_error("cannot write '" + path.string() + "'");
}

// The converged fraction of the flown runs of each law per 10° bin of φ0: bin centre, then one
// column per law (NaN where no run of the bin flew).
void write_phi0_fractions(const std::vector<LawSummary>& laws, const std::string& id, const fs::path& path) {
  std::ofstream out(path);
  out << "# phi0_bin_centre_deg converged_fraction_per_law  (" << id << ")\n";
  const std::size_t bins = laws.empty() ? 0 : laws.front().phi0_bins.size();
  for (std::size_t k = 0; k < bins; ++k) {
    out << number("%g", laws.front().phi0_bins[k].lo_deg + 5);
    for (const LawSummary& s : laws) {
      const AngleBin& b = s.phi0_bins[k];
      const std::uint64_t flown = b.runs - b.refused;
      out << ' ' << (flown ? number("%.10e", static_cast<double>(flown - b.failures) / static_cast<double>(flown))
                           : std::string("NaN"));
    }
    out << '\n';
  }
  if (!out) throw std::runtime_error("cannot write '" + path.string() + "'");
}

// One figure of a campaign: column k + 2 of `data` for law k, every string generated.
std::string campaign_plot(const std::string& data, const std::string& svg, const std::string& title,
                          const std::string& xlabel, const std::string& ylabel, const std::vector<std::string>& laws,
                          const std::string& settings, const char* style) {
  std::ostringstream s;
  s << "reset\nset encoding utf8\nset terminal svg size 720,420 dynamic font 'sans,10'\n"
    << "set output " << gnuplot_file(svg) << "\n"
    << "set title " << gp(title) << " noenhanced\nset grid\nset key below noenhanced\n"
    << "set xlabel " << gp(xlabel) << "\nset ylabel " << gp(ylabel) << "\n" << settings << "plot ";
  for (std::size_t k = 0; k < laws.size(); ++k)
    s << (k ? ", " : "") << gnuplot_file(data) << " using 1:" << k + 2 << " with " << style << " lw 1.5 dt "
      << k + 1 << " lc " << k + 1 << " title " << gp(laws[k]);
  s << "\nunset output\n";
  return s.str();
}

// A percentile for the page: "–" over no value, "∞" for an infinite one.
std::string percentile(const Percentiles& p, std::size_t level, const char* format) {
  if (p.count == 0) return "&ndash;";
  const double x = p.values[level];
  return std::isfinite(x) ? number(format, x) : std::string("&infin;");
}

// "law_a 3 of 50, law_b 0 of 50" for the caption: `count(law)` of each law's flown runs.
template <class Count>
std::string per_law(const CampaignRun& c, Count count) {
  std::string out;
  for (std::size_t l = 0; l < c.summaries.size(); ++l)
    out += (l ? ", " : "") + html(c.file.campaign.laws[l].law_name()) + " " + std::to_string(count(l)) + " of " +
           std::to_string(c.summaries[l].flown);
  return out;
}

}  // namespace

std::vector<CampaignRun> load_campaigns(const std::vector<std::string>& files, std::uint64_t runs,
                                        std::vector<std::string>& inputs) {
  std::vector<CampaignRun> campaigns;
  for (const std::string& f : files) {   // a malformed file: named with its key, exit 2
    campaigns.push_back({f, safe_id("campaign_" + std::to_string(campaigns.size() + 1) + "_", fs::path(f).stem().string()),
                         load_campaign(f), {}, {}});
    CampaignFile& file = campaigns.back().file;
    if (runs > 0) file.runs = runs;
    // The report holds and plots every run (~150 B a result); larger campaigns fly in shards.
    if (file.runs > 10'000'000)
      throw std::invalid_argument("campaign file '" + f + "': " + std::to_string(file.runs) +
                                  " runs per law exceed the report's 10^7 (fly it with etalon montecarlo --out DIR)");
    inputs.insert(inputs.end(), file.inputs.begin(), file.inputs.end());
  }
  return campaigns;
}

void run_campaigns(std::vector<CampaignRun>& campaigns, const fs::path& dir, std::string& script, const ProgressFactory& progress_to) {
  if (!campaigns.empty()) {
    Progress progress(progress_to, "report campaigns", campaigns.size());
    const int threads = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
    for (CampaignRun& c : campaigns) {
      const Campaign& campaign = c.file.campaign;
      progress.begin(c.id + ", " + std::to_string(c.file.runs) + " runs x " + std::to_string(campaign.laws.size()) + " laws");
      c.results = run_campaign(campaign, run_indices(c.file.runs), threads);
      std::vector<std::string> legends;
      std::vector<std::vector<double>> settling, torque, deviation;
      for (std::size_t l = 0; l < campaign.laws.size(); ++l) {
        c.summaries.push_back(summarize(c.results.by_law[l], c.file.confidence));
        legends.push_back(campaign_law_legend(campaign.laws[l]));  // generated text
        settling.emplace_back(), torque.emplace_back(), deviation.emplace_back();
        for (const RunResult& r : c.results.by_law[l]) {
          if (!r.flown()) continue;
          if (std::isfinite(r.settling_time)) settling.back().push_back(r.settling_time);   // never settled: counted
          if (std::isfinite(r.peak_torque)) torque.back().push_back(r.peak_torque);
          if (std::isfinite(r.max_mu_error) && r.max_mu_error > 0) deviation.back().push_back(r.max_mu_error);
        }
      }
      // The files and the titles name the id only; the file's name is the caller's, for the page.
      const std::string base = "data/" + c.id;
      write_histogram(histogram(settling, false), c.id + " settling time", dir / (base + "_settling.dat"));
      write_histogram(histogram(torque, false), c.id + " peak torque", dir / (base + "_torque.dat"));
      write_histogram(histogram(deviation, true), c.id + " max mu deviation", dir / (base + "_mu_error.dat"));
      write_phi0_fractions(c.summaries, c.id + " converged fraction", dir / (base + "_phi0.dat"));
      const std::string counts = "set yrange [0:*]\n";
      script += campaign_plot(base + "_settling.dat", "plots/" + c.id + "_settling.svg", c.id + ": settling time",
                              "settling time, s", "runs", legends, counts, "steps");
      script += campaign_plot(base + "_torque.dat", "plots/" + c.id + "_torque.svg", c.id + ": peak torque",
                              "max |U_X|, N m", "runs", legends, counts, "steps");
      script += campaign_plot(base + "_mu_error.dat", "plots/" + c.id + "_mu_error.svg",
                              c.id + ": max deviation from the exact transient", "max |μ − μ_{exact}| (log scale)", "runs",
                              legends, counts + "set logscale x\nset format x '10^{%L}'\n", "steps");
      script += campaign_plot(base + "_phi0.dat", "plots/" + c.id + "_phi0.svg", c.id + ": converged fraction by initial error angle",
                              "φ_0, deg (10 deg bins)", "converged fraction of the flown runs", legends,
                              "set xrange [0:180]\nset yrange [0:1.05]\nset xtics 0,30,180\n", "linespoints pt 7 ps 0.6");
      c.nominal = fly_nominal(c.file, c.id, dir, script);
      progress.end(c.passed() ? "every flown run converged" : "NOT every flown run converged");
    }
  }
}

void campaigns_html(std::ostream& h, const std::vector<CampaignRun>& campaigns) {
  if (!campaigns.empty()) {
    h << "<h2 id=\"campaigns_section\">Monte Carlo campaigns</h2>\n<p>Each campaign file is flown as <code>etalon montecarlo CAMPAIGN --runs N</code> "
         "flies it: every law the same dispersed runs, judged by the file's criteria. Percentiles are nearest-rank over "
         "the flown runs; a run that never settled has an infinite settling time (&infin;). The statement is the "
         "one-sided Clopper&ndash;Pearson lower bound on the converged probability at the file's confidence "
         "(with no failure in N runs, p = (1 &minus; C)<sup>1/N</sup>).</p>\n";
    for (const CampaignRun& c : campaigns) {
      // A campaign's failures are its finding (the singular laws' region near 180°), shown on the
      // page; they do not make the report fail.
      h << "<h3 id=\"" << html(c.id) << "\">" << html(printable(c.path)) << "</h3>\n<p>" << html(printable(describe(c.file)))
        << "; " << c.file.runs << " runs per law, seed " << c.file.campaign.seed << ", "
        << number("%.2f", c.results.wall_s) << " s wall.</p>\n<table id=\"" << html(c.id + "_laws")
        << "\"><thead><tr><th>law</th><th>equations</th><th>runs</th><th>flown</th><th>converged</th>"
           "<th>converged fraction</th><th>refused</th><th>settling p50, s</th><th>settling p99, s</th>"
           "<th>settling max, s</th><th>peak |U<sub>X</sub>| p99, N m</th><th>max |&mu; &minus; &mu;<sub>exact</sub>| "
           "max</th><th>statement</th></tr></thead><tbody>\n";
      for (std::size_t l = 0; l < c.summaries.size(); ++l) {
        const LawSummary& s = c.summaries[l];
        const RunSpec& law = c.file.campaign.laws[l];
        h << "<tr><td>" << html(law.law_name()) << "</td><td>" << html(law.baseline ? "baseline (not proved)" : law.law_equations())
          << "</td><td>" << s.runs
          << "</td><td>" << s.flown << "</td><td" << (s.converged == s.flown ? ">" : " class=\"bad\">") << s.converged
          << "</td><td>" << number("%.6f", s.converged_fraction) << "</td><td>" << s.refused << "</td><td>"
          << percentile(s.settling_time, 0, "%.4g") << "</td><td>" << percentile(s.settling_time, 2, "%.4g")
          << "</td><td>" << percentile(s.settling_time, 4, "%.4g") << "</td><td>" << percentile(s.peak_torque, 2, "%.4g")
          << "</td><td>" << (law.baseline ? std::string("&ndash; (no exact transient)") : percentile(s.max_mu_error, 4, "%.3e"))
          << "</td><td>" << html(reviewer_statement(s)) << "</td></tr>\n";
      }
      h << "</tbody></table>\n";
      h << "<p>Side by side: what each law predicts of its own transient, and what it flew.</p>\n"
        << comparison_html(c.file, c.summaries, c.nominal, c.id);
      const auto& by_law = c.results.by_law;
      auto runs_where = [&](auto pred) {
        return [&, pred](std::size_t l) {
          std::uint64_t n = 0;
          for (const RunResult& r : by_law[l])
            if (r.flown() && pred(r)) ++n;
          return n;
        };
      };
      std::uint64_t refused = 0;
      for (const LawSummary& s : c.summaries) refused += s.refused;
      const std::string refusals =
          refused ? " Refused runs (never flown) are in no figure: " +
                        per_law(c, [&](std::size_t l) { return c.summaries[l].refused; }) + " runs." : std::string();
      const std::pair<const char*, std::string> figures[] = {
          {"settling", "Settling time (the first time after which &phi; stays under " +
                           number("%g", c.file.campaign.criteria.settle_deg) + "&deg;) of the flown runs. Never settled, "
                           "not plotted: " + per_law(c, runs_where([](const RunResult& r) { return !std::isfinite(r.settling_time); })) + "."},
          {"torque", "Peak torque max |U<sub>X</sub>| of the flown runs."},
          {"mu_error", "Max |&mu; &minus; &mu;<sub>exact</sub>| of the flown runs, log-spaced bins. Zero (not on the log axis), "
                       "not plotted: " + per_law(c, runs_where([](const RunResult& r) { return !(r.max_mu_error > 0); })) + "."},
          {"phi0", "Converged fraction of the flown runs in each 10&deg; bin of the initial error angle &phi;<sub>0</sub> "
                   "(no point where no run of the bin flew)."}};
      for (const auto& [name, caption] : figures) {
        const std::string file = c.id + "_" + name;
        h << "<figure id=\"" << html(file) << "\"><img src=\"" << html(url("plots/" + file + ".svg", true)) << "\" alt=\""
          << html(file) << "\"><figcaption>" << caption << refusals << "</figcaption></figure>\n";
      }
    }
  }
}

}  // namespace etalon::report
