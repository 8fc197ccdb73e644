#pragma once
// etalon report DIR [--law ID]... [--scenario FILE|DIR]... [--campaign FILE]... [--campaign-runs N]
//                   [--sweeps] [--duration S] [--witness-points N] [--errata-json FILE]:
// the report's page (report/report.hpp) written to DIR, built aside and replacing an earlier report
// whole (app/verbs/report_publish.hpp). Prints what the page holds and its path. Exit 1 if a proof,
// a case or a scenario fails, 2 for the caller's input, 69 without gnuplot on PATH.
#include "app/cli/progress.hpp"
#include "report/report.hpp"

#include <CLI/CLI.hpp>

#include <string>

namespace etalon::app {

struct ReportCommandOptions {
  std::string dir;
  report::ReportOptions report;   // its progress: the command's, set by run_report
};

CLI::App* add_report_command(CLI::App& app, ReportCommandOptions& options);
int run_report(const ReportCommandOptions& options, Verbosity verbosity);

}  // namespace etalon::app
