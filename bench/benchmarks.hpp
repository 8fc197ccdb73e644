#pragma once
// The benchmarks of `etalon bench`: figures measured side by side in one run, reported (never
// asserted). Kernels by Google Benchmark; the closed-loop simulators by wall clock over whole runs.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace etalon::bench {

// Called when a measurement starts and ends (the etalon command's progress line).
struct StepHooks {
  std::function<void(const std::string& item)> begin = [](const std::string&) {};
  std::function<void(const std::string& detail)> end = [](const std::string&) {};
};

struct KernelFigures {
  std::string law, equations;
  double generated_ns = 0;     // the generated kernel, through the catalogue's pointer
  double handwritten_ns = -1;  // the hand-written Eigen twin (handwritten_laws.hpp); < 0: none
  double naive_ns = 0;         // GiNaC's unsimplified C output (naive_generate.cpp)
  double frontend_ns = 0;      // etalon::Law::evaluate (checks, Eigen conversions) around the kernel
  int generated_ops = 0, naive_ops = 0;
};

// How many benchmarks benchmark_kernels runs (each law: generated, naive, front end, twin if any).
std::size_t kernel_benchmark_count();
// Every law of the generated catalogue; `min_time_s` per benchmark (Google Benchmark's min time).
std::vector<KernelFigures> benchmark_kernels(double min_time_s, const StepHooks& hooks);

struct SimulatorFigures {
  double accuracy = 0;            // the target max |μ − μ_exact| both runs are matched to
  double etalon_tolerance = 0;    // Odeint abs = rel tolerance that meets it (loosest)
  double simbody_accuracy = 0;    // Simbody integrator accuracy that meets it (loosest)
  double etalon_run_s = 0;        // runtime closed loop (simulate_closed_loop), best of repeats
  double simbody_run_s = 0;       // Simbody, reporting only at the output times, best of repeats
  double max_mu_error_etalon = 0, max_mu_error_simbody = 0;   // at the output times
  bool matched = false;           // the two errors within a factor 2 of each other
  long etalon_samples = 0, simbody_steps = 0;
};

// The crosscheck scenario's (5.7)-(5.12) underdamped case (300 s, coning program, disturbance,
// from 170 deg) at each target accuracy: each simulator's loosest tolerance on a quarter-decade
// grid whose max |μ − μ_exact| over the output times is at most the target, then timed.
std::vector<SimulatorFigures> benchmark_simulators(const std::vector<double>& accuracies,
                                                   const StepHooks& hooks);

struct OnboardLoopFigures {
  double ms_per_run = 0;  // simulate_onboard, best of repeats
  long steps = 0;         // control steps (samples) per run
};

// The sampled loop (simulate_onboard): (5.7)-(5.12), p0 = 1, q0 = 0.25, the crosscheck scenario's
// program, disturbance and J, from 120 deg with its rate error, 300 s at 100 Hz.
OnboardLoopFigures benchmark_onboard_loop(const StepHooks& hooks);

}  // namespace etalon::bench
