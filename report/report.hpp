#pragma once
// The report: one HTML page, DIR/index.html, for a reviewer (the etalon command's `etalon report
// DIR`: app/verbs/report_command.hpp): the proof table, the errata table, the cross-check summary,
// the example scenarios' summary and, for each cross-check case and each scenario, gnuplot's plots
// of the error angle φ(t) (log scale), the rate error, the torque and |μ_sim − μ_exact|(t) (a
// scenario: the runtime loop and Simbody in one figure). DIR replaces an earlier report whole
// (report/report_directory.hpp); it must not hold an input. A scenario's figure, data files and
// anchor are named by a generated id, scenario_<k>_<safe stem>; its file name appears, escaped, on
// the page only.
// A Monte Carlo campaign file (ReportOptions::campaigns, as `etalon montecarlo` reads it:
// runtime/campaign/campaign_file.hpp) is flown for `campaign_runs` runs per law (default the
// file's "runs"; its own duration) and gets a section: its description, a summary row per law (as
// `etalon montecarlo` prints it, with the reviewer's statement) and four figures, the laws
// overlaid: histograms of the settling time, the peak torque |U_X| and max |μ − μ_exact|
// (log-spaced bins), and the converged fraction per 10° bin of φ0. Runs that never settled (or
// deviations that are zero) are counted in the caption, not plotted. Its ids are
// campaign_<k>_<safe stem>. Every file is loaded and checked before any work. The report fails
// (ReportSummary::ok) if a proof, a case or a scenario fails; a campaign's runs that do not
// converge are its finding (the singular laws near 180°), shown on the page, not a failure of the
// report. A directory of `scenarios` contributes its scenario files, not its campaign files (a
// top-level "laws").
// `sweeps` adds "The loop as flight has it": examples/tumble-179.99deg-100hz.json of the source
// tree (ReportOptions::source_root) flown by the runtime loop with one imperfection varied at a
// time — the controller rate (25–400 Hz), the gyro's white noise σ and constant bias (0–1e-3
// rad/s), the plant's inertia against the law's model (+0–20 %) — each a figure of
// max |μ − μ_exact| (log scale) against the factor and a table row per run, each the file's 100 s;
// and examples/saturated-slew.json beside examples/saturated-slew-designed.json, their φ(t) in one
// figure, the saturated time in its caption. A run that diverges or throws is a row saying so (not
// plotted), never the report's end; the section is a finding, never a failure of the report. Ids
// and files are sweep_<factor>.
#include "report/progress.hpp"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace etalon::report {

struct ReportOptions {
  std::vector<std::string> laws;   // proofs and cases of these laws only; default every law
  double duration = 0;             // simulated seconds per case and scenario; 0: their own (300 s)
  int witness_points = 16;
  std::vector<std::string> scenarios;   // scenario files or directories of them, run and plotted
  std::vector<std::string> campaigns;   // Monte Carlo campaign files, flown and summarized
  std::uint64_t campaign_runs = 0;      // runs per law of every campaign; 0: each file's "runs"
  std::string errata_json;         // the errata rows from `etalon errata --json FILE` (not recomputed)
  bool sweeps = false;             // the section of imperfection sweeps (examples/ of source_root)
  std::string source_root = ".";   // the source tree (the traceability matrix, the sweeps' examples)
  ProgressFactory progress;        // the long tasks' progress; empty: none shown
};

// What the page holds.
struct ReportSummary {
  std::size_t proofs = 0, errata_rows = 0, crosscheck_cases = 0, examples = 0, baseline_examples = 0, campaigns = 0;
  std::optional<double> sweeps_cpu_s;   // the sweeps' CPU seconds, with ReportOptions::sweeps
  bool ok = true;                       // every proof, cross-check case and scenario passed
};

class Report {
 public:
  // Loads and checks every input: an unknown law, a missing or malformed file is
  // std::invalid_argument naming it, before any work.
  explicit Report(ReportOptions options);
  ~Report();
  Report(const Report&) = delete;
  Report& operator=(const Report&) = delete;

  // The files and directories the report reads (the directory it is written to must hold none).
  const std::vector<std::string>& inputs() const;

  // Runs everything and writes the page into `dir`, an existing empty directory: index.html,
  // plots/, data/, plots.gp and gnuplot.log; `gnuplot` draws the plots (find_gnuplot()).
  // std::runtime_error if a file cannot be written or gnuplot fails.
  ReportSummary write(const std::filesystem::path& dir, const std::string& gnuplot);

 private:
  struct Loaded;
  ReportOptions options_;
  std::unique_ptr<Loaded> loaded_;
};

}  // namespace etalon::report
