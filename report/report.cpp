#include "report/report.hpp"

#include "report/gnuplot.hpp"
#include "report/math_render.hpp"
#include "report/page_text.hpp"
#include "report/report_sections.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace etalon::report {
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
       "closed around Simbody's and MuJoCo's rigid bodies and compared with the exact transient of its "
       "reference form and across the two engines.</p>\n";
  // Contents: every section of the page, then one section per law joining its proof, its prints
  // (the errata rows of its equations) and its cross-check figures.
  h << "<nav id=\"contents\"><h2>Contents</h2><ol><li><a href=\"#proofs_section\">Proofs</a></li>"
       "<li><a href=\"#laws\">Laws, one by one</a></li><li><a href=\"#errata_section\">Errata</a></li>";
  if (traceability) h << "<li><a href=\"#traceability_matrix\">Traceability</a></li>";
  h << "<li><a href=\"#crosscheck_section\">Cross-check on Simbody and MuJoCo</a></li>";
  if (examples) h << "<li><a href=\"#examples_section\">Example scenarios</a></li>";
  if (campaigns) h << "<li><a href=\"#campaigns_section\">Monte Carlo campaigns</a></li>";
  if (sweeps) h << "<li><a href=\"#flight\">The loop as flight has it</a></li>";
  h << "</ol></nav>\n";
}

}  // namespace

struct Report::Loaded {
  CrosscheckScenario scenario = default_scenario();
  std::vector<std::string> inputs;
  std::vector<ExampleRun> examples;
  std::vector<BaselineExample> baseline_examples;   // "law": "baseline:…" (baseline_examples.hpp)
  std::vector<CampaignRun> campaigns;
  std::optional<SweepsRun> sweeps;
  std::vector<symbolic::ErrataRow> errata_rows;
};

Report::Report(ReportOptions options) : options_(std::move(options)), loaded_(std::make_unique<Loaded>()) {
  // The caller's input first (an unknown law, a bad errata file), then the work (write).
  const ReportOptions& o = options_;
  Loaded& l = *loaded_;
  if (o.duration > 0) l.scenario.duration = o.duration;
  l.scenario.cases = cases_of(l.scenario, o.laws);   // an unknown law: std::invalid_argument naming it
  l.inputs = o.scenarios;
  load_examples(o.scenarios, o.duration, l.examples, l.baseline_examples, l.inputs);   // a malformed file: named
  l.campaigns = load_campaigns(o.campaigns, o.campaign_runs, l.inputs);
  if (o.sweeps) l.sweeps = load_sweeps(o.source_root, l.inputs);
  if (!o.errata_json.empty()) {
    l.errata_rows = errata(o.errata_json);
    l.inputs.push_back(o.errata_json);
  }
}

Report::~Report() = default;

const std::vector<std::string>& Report::inputs() const { return loaded_->inputs; }

ReportSummary Report::write(const fs::path& dir, const std::string& gnuplot) {
  const ReportOptions& o = options_;
  const ProgressFactory& progress_to = o.progress;
  Loaded& l = *loaded_;
  for (const char* sub : {"plots", "data"})
    if (!fs::create_directory(dir / sub))
      throw std::runtime_error("cannot create '" + (dir / sub).string() + "'");
  if (o.errata_json.empty()) {
    Progress progress(progress_to, "report errata", 1);
    progress.begin("every numbered formula of secs. 1, 2, 5");
    l.errata_rows = errata("");
    progress.end(std::to_string(l.errata_rows.size()) + " rows");
  }
  const std::vector<symbolic::ErrataRow>& errata_rows = l.errata_rows;
  const std::vector<ProofRow> proof_rows = proofs(o.laws, o.witness_points, progress_to);
  // The mathematics typeset offline (math_render.hpp) and the traceability matrix of the source tree.
  const bool have_katex = copy_katex(dir);
  const std::vector<EquationTrace> trace_rows = traceability_rows(o.source_root, errata_rows);

  std::string script;
  const std::vector<CrosscheckCaseRun> engine_runs = run_crosscheck_cases(l.scenario, dir, script, progress_to);
  std::vector<CrosscheckResult> results;   // Simbody's, beside each law
  for (const CrosscheckCaseRun& run : engine_runs) results.push_back(run.simbody);
  fly_baseline_examples(l.baseline_examples, progress_to);
  run_examples(l.examples, dir, script, progress_to);
  run_campaigns(l.campaigns, dir, script, progress_to);
  if (l.sweeps) run_sweeps(*l.sweeps, dir, script, progress_to);   // a finding: never the report's failure
  {
    std::ofstream f(dir / "plots.gp");
    if (!(f << script)) throw std::runtime_error("cannot write '" + (dir / "plots.gp").string() + "'");
  }
  run_gnuplot(gnuplot, dir.string(), "plots.gp", "gnuplot.log");

  std::ostringstream h;
  page_head(h, have_katex, !trace_rows.empty(), !l.examples.empty() || !l.baseline_examples.empty(),
            !l.campaigns.empty(), l.sweeps.has_value());
  bool ok = proofs_html(h, proof_rows, errata_rows);
  laws_html(h, proof_rows, errata_rows, results);
  errata_html(h, errata_rows);
  traceability_section_html(h, trace_rows);
  ok = crosscheck_html(h, l.scenario, engine_runs) && ok;
  ok = examples_html(h, l.examples) && ok;
  ok = baseline_examples_section(h, l.baseline_examples, l.examples) && ok;
  campaigns_html(h, l.campaigns);
  if (l.sweeps) h << sweeps_html(*l.sweeps);
  h << katex_render_script(have_katex) << "</body></html>\n";
  {
    std::ofstream f(dir / "index.html");
    if (!(f << h.str())) throw std::runtime_error("cannot write '" + (dir / "index.html").string() + "'");
  }
  ReportSummary summary;
  summary.proofs = proof_rows.size();
  summary.errata_rows = errata_rows.size();
  summary.crosscheck_cases = results.size();
  summary.examples = l.examples.size();
  summary.baseline_examples = l.baseline_examples.size();
  summary.campaigns = l.campaigns.size();
  if (l.sweeps) summary.sweeps_cpu_s = l.sweeps->cpu_s;
  summary.ok = ok;
  return summary;
}

}  // namespace etalon::report
