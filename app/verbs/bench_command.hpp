#pragma once
// etalon bench [--json FILE] [--min-time S] [--accuracy A]... [--no-simulators] [--no-proofs] [--no-campaigns]
//              [--examples DIR]:
// the benchmarks of bench/ (Google Benchmark for the kernels) printed as figures and ratios, and
// the proof suite's seconds. Targets are printed as met or missed, never asserted.
#include "app/cli/progress.hpp"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace etalon::app {

struct BenchOptions {
  std::string json_path;
  double min_time_s = 0.1;
  std::vector<double> accuracies = {1e-8, 1e-11};
  bool simulators = true;
  bool proofs = true;
  bool campaigns = true;   // the example campaigns
  std::string examples = "examples";  // where their files are (montecarlo-regular.json, montecarlo-sampled.json)
  int witness_points = 16;
};

CLI::App* add_bench_command(CLI::App& app, BenchOptions& options);
int run_bench(const BenchOptions& options, Verbosity verbosity);

}  // namespace etalon::app
