#include "app/report/report_command.hpp"

#include "app/cli/exit_status.hpp"
#include "app/report/gnuplot.hpp"
#include "app/report/math_render.hpp"
#include "app/report/page_text.hpp"
#include "app/report/report_directory.hpp"
#include "app/report/report_sections.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace etalon::app {
namespace {
namespace fs = std::filesystem;

// The page's head, its title and its contents: every section of the page, then one section per law
// joining its proof, its prints (the errata rows of its equations) and its cross-check figures.
void page_head(std::ostream& h, bool have_katex, bool traceability, bool examples, bool campaigns, bool sweeps) {
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
    << "<title>etalon report</title>\n" << katex_head(have_katex) << "<style>body{font-family:sans-serif;margin:2em;max-width:1100px}"
       "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;padding:2px 6px;"
       "font-size:90%}#errata td:nth-child(-n+3){white-space:nowrap}"
       "#errata td:last-child{overflow-wrap:anywhere}.note{font-size:80%;color:#555}th{background:#eee}.bad{color:#b00;font-weight:bold}img{max-width:100%}img.thumb{max-width:32%;margin-right:1%}"
       "</style></head><body>\n<h1>etalon report</h1>\n"
    << "<p>Chelnokov (2002), part 2: every law proved by computer algebra, its generated kernel "
       "closed around Simbody's rigid body and compared with the exact transient of its reference "
       "form.</p>\n";
  // Contents: every section of the page, then one section per law joining its proof, its prints
  // (the errata rows of its equations) and its cross-check figures.
  h << "<nav id=\"contents\"><h2>Contents</h2><ol><li><a href=\"#proofs_section\">Proofs</a></li>"
       "<li><a href=\"#laws\">Laws, one by one</a></li><li><a href=\"#errata_section\">Errata</a></li>";
  if (traceability) h << "<li><a href=\"#traceability_matrix\">Traceability</a></li>";
  h << "<li><a href=\"#crosscheck_section\">Cross-check on Simbody</a></li>";
  if (examples) h << "<li><a href=\"#examples_section\">Example scenarios</a></li>";
  if (campaigns) h << "<li><a href=\"#campaigns_section\">Monte Carlo campaigns</a></li>";
  if (sweeps) h << "<li><a href=\"#flight\">The loop as flight has it</a></li>";
  h << "</ol></nav>\n";
}

}  // namespace

CLI::App* add_report_command(CLI::App& app, ReportOptions& o) {
  CLI::App* r = app.add_subcommand("report", "one HTML page: proofs, errata, cross-check plots (gnuplot)");
  r->add_option("dir", o.dir,
                "directory to write (index.html, plots/, data/): built aside, then replaces DIR whole "
                "(new, empty or an earlier report only; never holding an input)")
      ->required();
  r->add_option("--law", o.laws, "only this law's proof and cases, by id or equations (repeatable)");
  r->add_option("--duration", o.duration, "simulated seconds per case (default 300)")->check(CLI::PositiveNumber);
  r->add_option("--witness-points", o.witness_points, "witness points per proof")->check(CLI::Range(1, 100000));
  r->add_option("--scenario", o.scenarios,
                 "also run and plot a scenario file, or every *.json of a directory (repeatable; "
                 "e.g. examples)");
  CLI::Option* campaign =
      r->add_option("--campaign", o.campaigns,
                    "also fly a Monte Carlo campaign file (as etalon montecarlo reads it) and summarize and plot its runs "
                    "(repeatable; e.g. examples/montecarlo-regular.json)");
  r->add_option("--campaign-runs", o.campaign_runs, "runs per law of every --campaign instead of the file's \"runs\"")
      ->check(CLI::Range(std::uint64_t{1}, campaign_envelope::max_runs))
      ->needs(campaign);
  r->add_flag("--sweeps", o.sweeps,
              "also the section \"The loop as flight has it\": examples/tumble-179.99deg-100hz.json of the source tree "
              "swept over controller rate, gyro noise and bias, inertia error, the saturated slew's start over its torque "
              "limit, each run beside its first-order prediction, and the saturated slew beside its designed twin (well "
              "under a second of CPU)");
  r->add_option("--errata-json", o.errata_json, "errata rows from `etalon errata --json FILE` instead of recomputing");
  return r;
}

int run_report(const ReportOptions& o, Verbosity verbosity) {
  // The caller's input first (an unknown law, a bad errata file), then the tool, then the work.
  CrosscheckScenario scenario = default_scenario();
  if (o.duration > 0) scenario.duration = o.duration;
  scenario.cases = cases_of(scenario, o.laws);   // an unknown law: std::invalid_argument naming it
  std::vector<std::string> inputs = o.scenarios;   // DIR is replaced whole: none of them in it
  std::vector<ExampleRun> examples;
  std::vector<BaselineExample> baseline_examples;   // "law": "baseline:…" (baseline_examples.hpp)
  load_examples(o.scenarios, o.duration, examples, baseline_examples, inputs);   // a malformed file: named, exit 2
  std::vector<CampaignRun> campaigns = load_campaigns(o.campaigns, o.campaign_runs, inputs);
  std::optional<SweepsRun> sweeps;
  if (o.sweeps) sweeps = load_sweeps(o.source_root, inputs);
  std::vector<symbolic::ErrataRow> errata_rows;
  if (!o.errata_json.empty()) {
    errata_rows = errata(o.errata_json);
    inputs.push_back(o.errata_json);
  }
  const fs::path final_dir = checked_report_dir(o.dir, inputs);
  const std::string gnuplot = find_gnuplot();
  if (gnuplot.empty()) {
    std::fprintf(stderr, "etalon report: gnuplot is not on PATH (Debian package gnuplot-nox; "
                         "scripts/install-deps installs it)\n");
    return kToolMissing;
  }
  // Everything is written into a temporary beside DIR, which replaces DIR at the end; an
  // exception on the way removes it and leaves DIR as it was.
  ReportDirectory out(final_dir);
  const fs::path& dir = out.work();
  for (const char* sub : {"plots", "data"})
    if (!fs::create_directory(dir / sub))
      throw std::runtime_error("cannot create '" + (dir / sub).string() + "'");
  if (o.errata_json.empty()) {
    Progress progress("report errata", 1, verbosity);
    progress.begin("every numbered formula of secs. 1, 2, 5");
    errata_rows = errata("");
    progress.end(std::to_string(errata_rows.size()) + " rows");
  }
  const std::vector<ProofRow> proof_rows = proofs(o.laws, o.witness_points, verbosity);
  // The mathematics typeset offline (math_render.hpp) and the traceability matrix of the source tree.
  const bool have_katex = copy_katex(dir);
  const std::vector<EquationTrace> trace_rows = traceability_rows(o.source_root, errata_rows);

  std::string script;
  const std::vector<CrosscheckResult> results = run_crosscheck_cases(scenario, dir, script, verbosity);
  fly_baseline_examples(baseline_examples, verbosity);
  run_examples(examples, dir, script, verbosity);
  run_campaigns(campaigns, dir, script, verbosity);
  if (sweeps) run_sweeps(*sweeps, dir, script, verbosity);   // a finding: never the report's failure
  {
    std::ofstream f(dir / "plots.gp");
    if (!(f << script)) throw std::runtime_error("cannot write '" + (dir / "plots.gp").string() + "'");
  }
  run_gnuplot(gnuplot, dir.string(), "plots.gp", "gnuplot.log");

  std::ostringstream h;
  page_head(h, have_katex, !trace_rows.empty(), !examples.empty() || !baseline_examples.empty(), !campaigns.empty(),
            sweeps.has_value());
  bool ok = proofs_html(h, proof_rows, errata_rows);
  laws_html(h, proof_rows, errata_rows, results);
  errata_html(h, errata_rows);
  traceability_section_html(h, trace_rows);
  ok = crosscheck_html(h, scenario, results) && ok;
  ok = examples_html(h, examples) && ok;
  ok = baseline_examples_section(h, baseline_examples, examples) && ok;
  campaigns_html(h, campaigns);
  if (sweeps) h << sweeps_html(*sweeps);
  h << katex_render_script(have_katex) << "</body></html>\n";
  {
    std::ofstream f(dir / "index.html");
    if (!(f << h.str())) throw std::runtime_error("cannot write '" + (dir / "index.html").string() + "'");
  }
  out.publish();
  const std::string page = (final_dir / "index.html").string();
  std::printf("report: %zu proofs, %zu errata rows, %zu cross-check cases, %zu example scenarios%s, %zu campaigns%s%s\n",
              proof_rows.size(), errata_rows.size(), results.size(), examples.size(),
              baseline_examples.empty() ? "" : (" (and " + std::to_string(baseline_examples.size()) + " of baselines)").c_str(),
              campaigns.size(),
              sweeps ? number(", sweeps (%.2f s CPU)", sweeps->cpu_s).c_str() : "",
              ok ? "" : " (SOMETHING FAILED: see the page)");
  std::printf("report: %s\n", page.c_str());
  return ok ? kOk : kCheckFailed;
}

}  // namespace etalon::app
