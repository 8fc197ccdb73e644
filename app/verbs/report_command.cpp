#include "app/verbs/report_command.hpp"

#include "app/cli/exit_status.hpp"
#include "app/verbs/report_publish.hpp"
#include "etalon/runtime/campaign/campaign_file.hpp"
#include "report/gnuplot.hpp"
#include "report/report_directory.hpp"

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <utility>

namespace etalon::app {

namespace {
// The report plots every run of its campaigns, held in memory (~150 B a result): a report's
// campaign stays within 10^7 runs per law; larger campaigns are flown in shards (montecarlo --out).
constexpr std::uint64_t max_report_campaign_runs = 10'000'000;
}  // namespace
namespace {
// The report's tasks as the command's progress line on stderr (app/cli/progress.hpp).
class CommandSteps : public report::ProgressSteps {
 public:
  CommandSteps(const std::string& task, std::size_t total, Verbosity verbosity) : progress_(task, total, verbosity) {}
  void begin(const std::string& item) override { progress_.begin(item); }
  void end(const std::string& detail) override { progress_.end(detail); }

 private:
  Progress progress_;
};
}  // namespace

CLI::App* add_report_command(CLI::App& app, ReportCommandOptions& options) {
  report::ReportOptions& o = options.report;
  CLI::App* r = app.add_subcommand("report", "one HTML page: proofs, errata, cross-check plots (gnuplot)");
  r->add_option("dir", options.dir,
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
      ->check(CLI::Range(std::uint64_t{1}, max_report_campaign_runs))
      ->needs(campaign);
  r->add_flag("--sweeps", o.sweeps,
              "also the section \"The loop as flight has it\": examples/tumble-179.99deg-100hz.json of the source tree "
              "swept over controller rate, gyro noise and bias, inertia error, the saturated slew's start over its torque "
              "limit, each run beside its first-order prediction, and the saturated slew beside its designed twin (well "
              "under a second of CPU)");
  r->add_option("--errata-json", o.errata_json, "errata rows from `etalon errata --json FILE` instead of recomputing");
  return r;
}

int run_report(const ReportCommandOptions& options, Verbosity verbosity) {
  report::ReportOptions o = options.report;
  o.progress = [verbosity](const std::string& task, std::size_t total) {
    return std::make_unique<CommandSteps>(task, total, verbosity);
  };
  // The caller's input first (an unknown law, a bad file, DIR), then the tool, then the work.
  report::Report page(std::move(o));
  const std::filesystem::path final_dir = report::checked_report_dir(options.dir, page.inputs());
  const std::string gnuplot = report::find_gnuplot();
  if (gnuplot.empty()) {
    std::fprintf(stderr, "etalon report: gnuplot is not on PATH (Debian package gnuplot-nox; "
                         "scripts/install-deps installs it)\n");
    return kToolMissing;
  }
  // Everything is written into a temporary beside DIR, which replaces DIR at the end; an
  // exception on the way removes it and leaves DIR as it was.
  ReportDirectory out(final_dir);
  const report::ReportSummary s = page.write(out.work(), gnuplot);
  out.publish();
  const std::string index = (final_dir / "index.html").string();
  char sweeps[64] = "";
  if (s.sweeps_cpu_s) std::snprintf(sweeps, sizeof sweeps, ", sweeps (%.2f s CPU)", *s.sweeps_cpu_s);
  std::printf("report: %zu proofs, %zu errata rows, %zu cross-check cases, %zu example scenarios%s, %zu campaigns%s%s\n",
              s.proofs, s.errata_rows, s.crosscheck_cases, s.examples,
              s.baseline_examples == 0 ? "" : (" (and " + std::to_string(s.baseline_examples) + " of baselines)").c_str(),
              s.campaigns, sweeps, s.ok ? "" : " (SOMETHING FAILED: see the page)");
  std::printf("report: %s\n", index.c_str());
  return s.ok ? kOk : kCheckFailed;
}

}  // namespace etalon::app
