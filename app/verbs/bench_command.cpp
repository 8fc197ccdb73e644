#include "app/verbs/bench_command.hpp"

#include "app/cli/output_files.hpp"
#include "etalon/runtime/scenario/echoed_text.hpp"

#include "bench/benchmarks.hpp"
#include "etalon/runtime/campaign/campaign_file.hpp"
#include "etalon/runtime/campaign/lockstep_group.hpp"
#include "symbolic/closed_loop_proof.hpp"
#include "symbolic/errata.hpp"
#include "symbolic/law.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>
#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace etalon::app {
namespace {
using nlohmann::json;

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

bench::StepHooks hooks_of(Progress& progress) {
  bench::StepHooks h;
  h.begin = [&progress](const std::string& item) { progress.begin(item); };
  h.end = [&progress](const std::string& detail) { progress.end(detail); };
  return h;
}

json kernels_report(const std::vector<bench::KernelFigures>& figures) {
  std::printf("kernels: ns per call (Google Benchmark), operations; ratios measured in this run\n");
  std::printf("%-14s %-14s %9s %9s %9s %9s %8s %8s %6s %6s %8s\n", "law", "equations", "generated",
              "handwrit", "naive", "frontend", "gen/hand", "fe/gen", "ops", "naive", "ops x");
  json rows = json::array();
  int twins = 0, as_fast = 0, ops_halved = 0, frontend_ok = 0;
  for (const auto& f : figures) {
    const bool twin = f.handwritten_ns >= 0;
    char hand[16] = "-", ratio[16] = "-";
    if (twin) {
      std::snprintf(hand, sizeof hand, "%.1f", f.handwritten_ns);
      std::snprintf(ratio, sizeof ratio, "%.2f", f.generated_ns / f.handwritten_ns);
      ++twins;
      as_fast += f.generated_ns <= f.handwritten_ns;
    }
    const double ops_ratio = static_cast<double>(f.naive_ops) / f.generated_ops;
    ops_halved += ops_ratio >= 2;
    frontend_ok += f.frontend_ns <= 1.5 * f.generated_ns;
    std::printf("%-14s %-14s %9.1f %9s %9.1f %9.1f %8s %8.2f %6d %6d %8.2f\n", f.law.c_str(),
                f.equations.c_str(), f.generated_ns, hand, f.naive_ns, f.frontend_ns, ratio,
                f.frontend_ns / f.generated_ns, f.generated_ops, f.naive_ops, ops_ratio);
    rows.push_back({{"law", f.law}, {"equations", f.equations}, {"generated_ns", f.generated_ns},
                    {"handwritten_ns", twin ? json(f.handwritten_ns) : json(nullptr)},
                    {"naive_ns", f.naive_ns}, {"frontend_ns", f.frontend_ns},
                    {"generated_ops", f.generated_ops}, {"naive_ops", f.naive_ops}});
  }
  // The lanes: ns per instant on each instruction set, and how far from the arithmetic limit
  // (operations / (doubles per cycle x clock)).
  const double ghz = bench::clock_ghz(), per_cycle = bench::arithmetic_doubles_per_cycle();
  std::printf("kernel lanes: ns per instant over %zu instants per call as columns (the same generated template for "
              "double and xsimd batches); limit = ops / (%.0f doubles per cycle x %.2f GHz)\n",
              bench::kLaneInstants, per_cycle, ghz);
  std::printf("%-14s", "law");
  if (!figures.empty())
    for (const auto& l : figures.front().lanes) std::printf(" %9s", (l.set + "x" + std::to_string(l.width)).c_str());
  std::printf(" %9s %9s %9s\n", "limit", "best/lim", "scal/best");
  for (std::size_t i = 0; i < figures.size(); ++i) {
    const auto& f = figures[i];
    std::printf("%-14s", f.law.c_str());
    double best = INFINITY, scalar = 0;
    json lanes = json::array();
    for (const auto& l : f.lanes) {
      std::printf(" %9.2f", l.ns_per_instant);
      best = std::min(best, l.ns_per_instant);
      if (l.set == "scalar") scalar = l.ns_per_instant;
      lanes.push_back({{"set", l.set}, {"width", l.width}, {"ns_per_instant", l.ns_per_instant}});
    }
    const double limit = ghz > 0 ? f.generated_ops / (per_cycle * ghz) : 0;
    std::printf(" %9.2f %9.2f %9.2f\n", limit, limit > 0 ? best / limit : 0.0, scalar / best);
    rows[i]["lanes"] = lanes;
    rows[i]["lanes_limit_ns"] = limit;
  }
  const int n = static_cast<int>(figures.size());
  std::printf("target generated <= hand-written: %d of %d laws with a twin (%d have none)\n", as_fast,
              twins, n - twins);
  std::printf("target operations >= 2x fewer than unsimplified: %d of %d laws\n", ops_halved, n);
  std::printf("target front end <= 1.5x the bare kernel: %d of %d laws\n", frontend_ok, n);
  return rows;
}

json simulators_report(const std::vector<bench::SimulatorFigures>& figures) {
  std::printf("closed loop, (5.7)-(5.12) underdamped, 300 s from 170 deg, error at the 1-s outputs:\n");
  std::printf("%-9s %-10s %-10s %-11s %-11s %-11s %-11s %-8s %s\n", "target", "etalon_tol", "simbody_acc",
              "etalon_s", "simbody_s", "err_etalon", "err_simbody", "ratio", "matched");
  json rows = json::array();
  for (const auto& f : figures) {
    std::printf("%-9.0e %-10.2e %-10.2e %-11.3e %-11.3e %-11.2e %-11.2e %-8.0f %s\n", f.accuracy,
                f.etalon_tolerance, f.simbody_accuracy, f.etalon_run_s, f.simbody_run_s,
                f.max_mu_error_etalon, f.max_mu_error_simbody, f.simbody_run_s / f.etalon_run_s,
                f.matched ? "yes (errors within 2x)" : "NO (errors differ by more than 2x)");
    std::printf("target simulator >= 150x Simbody at %.0e: %s\n", f.accuracy,
                f.simbody_run_s >= 150 * f.etalon_run_s ? "met" : "missed");
    rows.push_back({{"accuracy", f.accuracy}, {"etalon_run_s", f.etalon_run_s},
                    {"simbody_run_s", f.simbody_run_s}, {"max_mu_error_etalon", f.max_mu_error_etalon},
                    {"max_mu_error_simbody", f.max_mu_error_simbody},
                    {"etalon_tolerance", f.etalon_tolerance}, {"simbody_accuracy", f.simbody_accuracy},
                    {"matched", f.matched}, {"etalon_samples", f.etalon_samples},
                    {"simbody_steps", f.simbody_steps}});
  }
  return rows;
}

// The example campaigns through the campaign library, on 1 and 2 threads, and where a sampled
// control step goes.
// The two example campaigns under `dir`, continuous and sampled, with the runs each is flown for.
std::vector<std::pair<std::string, std::uint64_t>> example_campaigns(const std::string& dir) {
  return {{dir + "/montecarlo-regular.json", 4000}, {dir + "/montecarlo-sampled.json", 50}};
}

json campaigns_report(const std::string& dir, Progress& progress) {
  bench::StepHooks hooks = hooks_of(progress);
  json rows = json::array();
  std::printf("campaigns: runs x laws per second over the wall time (run_campaign, best of 2; lanes 1: each run "
              "alone, the scalar path; more: runs in lockstep, the integrators' steps over SIMD lanes)\n");
  const auto files = example_campaigns(dir);
  for (const auto& [file, runs] : files) {
    for (std::size_t l : {std::size_t{1}, default_lockstep_lanes()})  // the sampled loop's too, measured
      for (int threads : {1, 2}) {
        const bench::CampaignFigures f = bench::benchmark_campaign(file, runs, threads, l, 2, hooks);
        std::printf("  %-34s %6llu runs x %zu laws, %d thread%s, %2zu lane%s: %9.1f runs/s (%.2f s)\n",
                    terminal_text(file, kEchoPathChars).c_str(), static_cast<unsigned long long>(runs), f.laws, threads,
                    threads == 1 ? " " : "s", l, l == 1 ? " " : "s", f.runs_per_s, f.wall_s);
        rows.push_back({{"file", file}, {"runs", runs}, {"laws", f.laws}, {"threads", threads}, {"lanes", l},
                        {"wall_s", f.wall_s}, {"runs_per_s", f.runs_per_s}});
      }
  }
  const bench::StepBreakdown b = bench::benchmark_sampled_step(files[1].first, 3, hooks);
  const double ghz = bench::clock_ghz(), per_cycle = bench::arithmetic_doubles_per_cycle();
  const double kernel_ops = b.law_evaluations_per_step * b.law_operations + b.error_evaluations_per_step * b.error_operations;
  const double limit_us = ghz > 0 ? kernel_ops / (per_cycle * ghz) / 1e3 : 0;
  std::printf("sampled control step, %s run 0 (%ld steps): %.3f us = controller %.3f + plant %.3f + sample, sensor "
              "and checks %.3f + dense figures %.3f; its kernels' arithmetic (%g ops) %.3f us at the limit, %.0fx\n",
              b.law.c_str(), b.steps, b.whole_us, b.controller_us, b.plant_us, b.rest_us(), b.figures_us(), kernel_ops,
              limit_us, limit_us > 0 ? b.whole_us / limit_us : 0.0);
  return {{"runs", rows},
          {"sampled_step", {{"law", b.law}, {"steps", b.steps}, {"whole_us", b.whole_us}, {"controller_us", b.controller_us},
                            {"plant_us", b.plant_us}, {"rest_us", b.rest_us()}, {"figures_us", b.figures_us()},
                            {"kernel_ops", kernel_ops}, {"kernel_limit_us", limit_us}}}};
}

// The proof suite as `etalon verify` runs it: each law's proof and derivation comparison.
json proofs_report(int witness_points, Progress& progress) {
  json laws = json::array();
  const auto t0 = std::chrono::steady_clock::now();
  bool ok = true;
  for (const symbolic::Law* l : symbolic::law_catalogue()) {
    progress.begin(l->id());
    const auto start = std::chrono::steady_clock::now();
    const symbolic::ProofReport r = symbolic::prove_closed_loop(*l, {}, witness_points);
    bool agrees = true;
    for (const auto& e : symbolic::compare_with_derivation(*l, {}, false)) agrees = agrees && e.agrees;
    const double s = seconds_since(start);
    ok = ok && r.proved() && agrees;
    progress.end(r.proved() && agrees ? "proved" : "NOT proved");
    laws.push_back({{"law", l->id()}, {"equations", l->equations()}, {"seconds", s}, {"proved", r.proved() && agrees}});
  }
  const double total = seconds_since(t0);
  std::printf("proofs: %zu laws, %.2f s in all (%d witness points), %s; target under 10 s: %s\n",
              laws.size(), total, witness_points, ok ? "every law proved" : "NOT every law proved",
              total < 10 ? "met" : "missed");
  return {{"total_s", total}, {"laws", laws}, {"witness_points", witness_points}, {"proved", ok}};
}

}  // namespace

CLI::App* add_bench_command(CLI::App& app, BenchOptions& o) {
  CLI::App* b = app.add_subcommand("bench", "benchmarks: kernels, front end, simulators, proofs");
  b->add_option("--json", o.json_path, "write the figures as JSON");
  b->add_option("--min-time", o.min_time_s, "Google Benchmark's minimum seconds per kernel benchmark")
      ->check(CLI::PositiveNumber);
  b->add_option("--accuracy", o.accuracies, "target max |mu - mu_exact| of the simulator runs (repeatable)")
      ->check(CLI::PositiveNumber);
  b->add_flag("!--no-simulators", o.simulators, "skip the closed-loop simulators");
  b->add_flag("!--no-proofs", o.proofs, "skip the proof suite");
  b->add_flag("!--no-campaigns", o.campaigns, "skip the example campaigns");
  b->add_option("--examples", o.examples,
                "the directory with montecarlo-regular.json and montecarlo-sampled.json (default: examples, "
                "under the working directory); read and checked before any benchmark runs");
  b->add_option("--witness-points", o.witness_points, "witness points per proof (as etalon verify)")
      ->check(CLI::Range(1, 100000));
  return b;
}

int run_bench(const BenchOptions& o, Verbosity verbosity) {
  const auto t0 = std::chrono::steady_clock::now();
  OutputFiles out;   // --json: checked before any work, written whole after it (output_files.hpp)
  const std::string json_file = o.json_path.empty() ? "" : out.add("--json", o.json_path);
  // The campaign files read and checked first: a missing or malformed one is refused (exit 2)
  // before any benchmark has run.
  if (o.campaigns)
    for (const auto& [file, runs] : example_campaigns(o.examples)) (void)load_campaign(file);
  json report;
  {
    Progress progress("bench kernels", bench::kernel_benchmark_count(), verbosity);
    report["kernels"] = kernels_report(bench::benchmark_kernels(o.min_time_s, hooks_of(progress)));
  }
  report["simulator"] = json::array();
  if (o.simulators) {
    Progress progress("bench simulators", 2 * o.accuracies.size(), verbosity);
    report["simulator"] = simulators_report(bench::benchmark_simulators(o.accuracies, hooks_of(progress)));
  }
  report["mujoco"] = json::array();
  if (o.simulators) {
    Progress progress("bench MuJoCo", 3, verbosity);
    std::printf("MuJoCo closed loop, the same case, RK4 at a fixed step (error over every step):\n");
    std::printf("%-10s %-11s %-9s %-10s %s\n", "step_s", "err_mujoco", "steps", "run_s", "us_per_step");
    for (const bench::MujocoFigures& f : bench::benchmark_mujoco(hooks_of(progress))) {
      std::printf("%-10.0e %-11.2e %-9ld %-10.3f %.2f\n", f.timestep, f.max_mu_error, f.steps, f.run_s,
                  1e6 * f.run_s / static_cast<double>(f.steps));
      report["mujoco"].push_back({{"timestep", f.timestep}, {"max_mu_error", f.max_mu_error}, {"steps", f.steps},
                                  {"run_s", f.run_s}});
    }
  }
  report["onboard_loop"] = json::object();
  if (o.simulators) {
    Progress progress("bench onboard loop", 1, verbosity);
    const bench::OnboardLoopFigures f = bench::benchmark_onboard_loop(hooks_of(progress));
    std::printf("onboard loop, 300 s at 100 Hz: ms per run %.2f (%ld control steps, %.3f us each), "
                "(5.7)-(5.12) p0 = 1, q0 = 0.25 from 120 deg\n",
                f.ms_per_run, f.steps, 1e3 * f.ms_per_run / static_cast<double>(f.steps));
    report["onboard_loop"] = {{"ms_per_run", f.ms_per_run}, {"steps", f.steps}};
  }
  report["campaigns"] = json::object();
  if (o.campaigns) {
    Progress progress("bench campaigns", 9, verbosity);
    report["campaigns"] = campaigns_report(o.examples, progress);
  }
  report["proofs"] = json::object();
  if (o.proofs) {
    Progress progress("bench proofs", symbolic::law_catalogue().size(), verbosity);
    report["proofs"] = proofs_report(o.witness_points, progress);
  }
  report["total_s"] = seconds_since(t0);
  if (!json_file.empty()) write_json_file(json_file, report);
  out.commit();
  std::printf("bench: done in %.1f s%s%s\n", seconds_since(t0), o.json_path.empty() ? "" : ", figures in ",
              terminal_text(o.json_path, kEchoPathChars).c_str());
  return 0;
}

}  // namespace etalon::app
