#pragma once
// The benchmarks of `etalon bench`: figures measured side by side in one run, reported (never
// asserted). Kernels by Google Benchmark; the closed-loop simulators by wall clock over whole runs.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace etalon::bench {

// Called when a measurement starts and ends (the etalon command's progress line).
struct StepHooks {
  std::function<void(const std::string& item)> begin = [](const std::string&) {};
  std::function<void(const std::string& detail)> end = [](const std::string&) {};
};

// A law's kernel over lanes (runtime/flight/kernel_lanes.hpp) on one instruction set.
struct LaneFigures {
  std::string set;          // "scalar", "sse2", "avx2", "avx512f"
  std::size_t width = 1;    // instants per batch
  double ns_per_instant = 0;  // law_kernel_columns over kLaneInstants instants, per instant
};

// Instants per call of the lanes benchmarks (a campaign's lanes are as many runs as it has).
constexpr std::size_t kLaneInstants = 1024;

struct KernelFigures {
  std::string law, equations;
  std::vector<LaneFigures> lanes;  // every instruction set that runs here, narrowest first
  double generated_ns = 0;     // the generated kernel, through the catalogue's pointer
  double handwritten_ns = -1;  // the hand-written Eigen twin (handwritten_laws.hpp); < 0: none
  double naive_ns = 0;         // GiNaC's unsimplified C output (naive_generate.cpp)
  double frontend_ns = 0;      // etalon::Law::evaluate (checks, Eigen conversions) around the kernel
  int generated_ops = 0, naive_ops = 0;
};

// How many benchmarks benchmark_kernels runs (each law: generated, naive, front end, twin if any,
// and the lanes of every instruction set that runs here).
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

struct MujocoFigures {
  double timestep = 0;       // MuJoCo's fixed RK4 step, s
  double max_mu_error = 0;   // max |μ − μ_exact| over every step
  long steps = 0;
  double run_s = 0;          // reporting only at the output times, best of repeats
};

// The same case on MuJoCo (verify/mujoco_closed_loop.hpp) at the cross-check's step 1e-3 s and at
// twice and half of it: its own error (second order in the step, down to the floor its compiled
// inertia leaves) and its cost.
std::vector<MujocoFigures> benchmark_mujoco(const StepHooks& hooks);

struct OnboardLoopFigures {
  double ms_per_run = 0;  // simulate_onboard, best of repeats
  long steps = 0;         // control steps (samples) per run
};

// The sampled loop (simulate_onboard): (5.7)-(5.12), p0 = 1, q0 = 0.25, the crosscheck scenario's
// program, disturbance and J, from 120 deg with its rate error, 300 s at 100 Hz.
OnboardLoopFigures benchmark_onboard_loop(const StepHooks& hooks);

// The processor's clock, GHz, as the kernel reports it (/proc/cpuinfo "cpu MHz"; 0 if unknown):
// what the arithmetic limit of the lanes is stated at.
double clock_ghz();
// Doubles of +, -, *, / the processor retires per cycle at best, taken as a core with two multiply
// and two add pipes of at most 256 bits (AMD Zen 4, this machine; AVX-512 runs on them in two
// halves): 4 pipes × min(lanes, 4). A stated model, not a measurement.
double arithmetic_doubles_per_cycle();

struct CampaignFigures {
  std::string file;          // the campaign file flown
  int threads = 1;
  std::size_t lanes = 1;     // runs in lockstep per thread (1: each run alone, the scalar path)
  std::uint64_t runs = 0;    // run indices 0..runs-1, every law of the file
  std::size_t laws = 0;
  double wall_s = 0;
  double runs_per_s = 0;     // runs x laws over the wall time, as `etalon montecarlo` prints it
};

// The campaign `file` over `runs` run indices on `threads` threads with `lanes` lockstep lanes
// (run_campaign), best of `repeats`.
CampaignFigures benchmark_campaign(const std::string& file, std::uint64_t runs, int threads, std::size_t lanes,
                                   int repeats, const StepHooks& hooks);

// Where a control step of the sampled loop goes: run 0 of the campaign `file`'s first law, flown
// whole (fly: the loop and the run's dense figures), the loop alone (fly_onboard, no observer),
// the controller alone (its updates on that run's measured rates), the plant alone (its held-torque
// intervals from that run's states and torques). µs per control step, best of `repeats`.
// std::invalid_argument for a continuous or baseline campaign, or a run with attitude fixes or an
// unmodelled torque (the parts would not add up to the run).
struct StepBreakdown {
  std::string file, law;
  long steps = 0;
  double whole_us = 0, loop_us = 0, controller_us = 0, plant_us = 0;
  double figures_us() const { return whole_us - loop_us; }
  double rest_us() const { return loop_us - controller_us - plant_us; }  // sample, sensors, checks
  int law_evaluations_per_step = 4;   // the controller's RK4 stages k2..k4 and the sample's
  int error_evaluations_per_step = 4; // the sample's μ, the interval's end and two probes
  int law_operations = 0, error_operations = 0;
};
StepBreakdown benchmark_sampled_step(const std::string& file, int repeats, const StepHooks& hooks);

}  // namespace etalon::bench
