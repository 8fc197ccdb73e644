#include "bench/benchmarks.hpp"

#include "bench/handwritten_laws.hpp"
#include "bench_naive/naive_kernels.hpp"
#include "etalon/generated/catalogue.hpp"
#include "etalon/runtime/design/exact_transient.hpp"
#include "etalon/runtime/campaign/campaign_file.hpp"
#include "etalon/runtime/campaign/campaign_runner.hpp"
#include "etalon/runtime/campaign/dispersions.hpp"
#include "etalon/runtime/flight/kernel_lanes.hpp"
#include "etalon/runtime/flight/law.hpp"
#include "etalon/runtime/flight/onboard_controller.hpp"
#include "etalon/runtime/scenario/fly.hpp"
#include "etalon/runtime/simulation/plant_step.hpp"
#include "etalon/runtime/simulation/closed_loop.hpp"
#include "etalon/runtime/simulation/gyro_sensor.hpp"
#include "etalon/runtime/simulation/onboard_loop.hpp"
#include "etalon/runtime/simulation/sensor_model.hpp"
#include "verify/crosscheck.hpp"
#include "verify/mujoco_closed_loop.hpp"
#include "verify/simbody_closed_loop.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <stdexcept>

namespace etalon::bench {
namespace {

// One instant for every kernel: λ 90° about x, λ° = (½, ½, ½, ½) (ν0* = 0.71, inside the singular
// laws' margin), small rates, non-diagonal J; gains 1, 0.25 alternating; s = 1, ω0 = 0.
struct Instant {
  generated::LawInputs in{{std::sqrt(0.5), std::sqrt(0.5), 0, 0}, {0.1, -0.2, 0.05}, {0.5, 0.5, 0.5, 0.5},
                          {0.01, 0.02, -0.03}, {1e-3, 0, -2e-3}, {12, 9, 7, -1.5, 0.8, -0.6},
                          {0.01, -0.02, 0.005}};
  double gains[generated::max_gains]{};
  double states[generated::max_states] = {1.0, 0.0};
  explicit Instant(const generated::LawEntry& law) {
    for (int i = 0; i < law.gain_count; ++i) gains[i] = i % 2 ? 0.25 : 1.0;
  }
};

void run_kernel(benchmark::State& state, generated::LawKernel kernel, const generated::LawEntry& law) {
  Instant x(law);
  generated::LawOutputs out{};
  for (auto _ : state) {
    benchmark::DoNotOptimize(kernel);   // called through a pointer it cannot see through
    benchmark::DoNotOptimize(x.in);
    kernel(x.in, x.gains, x.states, &out);
    benchmark::DoNotOptimize(out);
    benchmark::ClobberMemory();
  }
}

LawGains gains_of(const generated::LawEntry& law, const double* g) {
  using V3 = Eigen::Vector3d;
  using V4 = Eigen::Vector4d;
  switch (law.gains) {
    case GainStructure::scalar: return ScalarGains(g[0], g[1]);
    case GainStructure::matrix:
      return LawGains::matrix(V3(g[0], g[1], g[2]), V3(g[3], g[4], g[5]), V3(g[6], g[7], g[8]),
                              V3(g[9], g[10], g[11]));
    case GainStructure::quaternion: return LawGains::quaternion(V4(g[0], g[1], g[2], g[3]), V4(g[4], g[5], g[6], g[7]));
  }
  throw std::logic_error("unknown gain structure");
}

void run_frontend(benchmark::State& state, const generated::LawEntry& entry) {
  const Instant x(entry);
  const Law law(entry);
  const auto q = [](const double* a) { return Eigen::Quaterniond(a[0], a[1], a[2], a[3]); };
  const auto v = [](const double* a) { return Eigen::Vector3d(a[0], a[1], a[2]); };
  Eigen::Quaterniond lambda = q(x.in.lambda);
  const Eigen::Vector3d omega = v(x.in.omega_x);
  const ProgramSample program{q(x.in.lambda_p), v(x.in.omega_z), v(x.in.eps_z)};
  const LawStates states(x.states[0], x.states[1]);
  const LawGains gains = gains_of(entry, x.gains);
  Eigen::Matrix3d J;
  J << 12, -1.5, 0.8, -1.5, 9, -0.6, 0.8, -0.6, 7;
  const InertiaTensor inertia(J);
  const Eigen::Vector3d M = v(x.in.M);
  for (auto _ : state) {
    benchmark::DoNotOptimize(lambda);
    LawOutput out = law.evaluate(lambda, omega, program, states, gains, inertia, M);
    benchmark::DoNotOptimize(out);
    benchmark::ClobberMemory();
  }
}

constexpr InstructionSet kSets[] = {InstructionSet::scalar, InstructionSet::sse2, InstructionSet::avx2,
                                    InstructionSet::avx512f};

// kLaneInstants instants near the benchmark's one (attitudes and rates turned a little each), as a
// campaign's lanes are: different runs of one law.
void run_lanes(benchmark::State& state, const generated::LawEntry* catalogue_entry, InstructionSet set) {
  const generated::LawEntry& entry = *catalogue_entry;   // the catalogue's own: the lanes look it up
  const Instant x(entry);
  const Law law(entry);
  std::vector<generated::LawInputs> in(kLaneInstants, x.in);
  for (std::size_t i = 0; i < kLaneInstants; ++i) {
    const double d = 1e-3 * static_cast<double>(i);
    in[i].omega_x[0] += d, in[i].omega_z[1] -= d, in[i].lambda[1] += d;
  }
  // As columns, the layout of a campaign's lanes (a batch loads in place).
  std::vector<std::vector<double>> columns(26 + 2 * generated::max_gains + 8, std::vector<double>(kLaneInstants));
  LawColumns c{};
  OutputColumns out{};
  for (std::size_t i = 0; i < kLaneInstants; ++i) {
    double row[26];
    std::memcpy(row, static_cast<const void*>(&in[i]), sizeof row);
    for (std::size_t f = 0; f < 26; ++f) columns[f][i] = row[f];
    for (int f = 0; f < entry.gain_count; ++f) columns[26 + static_cast<std::size_t>(f)][i] = x.gains[f];
    for (int f = 0; f < entry.state_count; ++f) columns[26 + generated::max_gains + static_cast<std::size_t>(f)][i] = x.states[f];
  }
  for (std::size_t f = 0; f < 26; ++f) c.in[f] = columns[f].data();
  for (std::size_t f = 0; f < generated::max_gains; ++f) c.gains[f] = columns[26 + f].data();
  for (std::size_t f = 0; f < generated::max_states; ++f) c.states[f] = columns[26 + generated::max_gains + f].data();
  for (std::size_t f = 0; f < 8; ++f) out.out[f] = columns[26 + 2 * generated::max_gains + f].data();
  for (auto _ : state) {
    benchmark::DoNotOptimize(c.in[0]);
    law_kernel_columns(law, kLaneInstants, c, out, set);
    benchmark::DoNotOptimize(out.out[0]);
    benchmark::ClobberMemory();
  }
}

// Collects ns per iteration by benchmark name; prints nothing (the caller prints the table).
class Collector : public benchmark::BenchmarkReporter {
 public:
  explicit Collector(const StepHooks& hooks) : hooks_(hooks) {}
  bool ReportContext(const Context&) override { return true; }
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      if (r.error_occurred) throw std::runtime_error("benchmark " + r.benchmark_name() + ": " + r.error_message);
      ns[r.run_name.function_name] = r.GetAdjustedRealTime();   // time unit: ns (the default)
      char detail[64];
      std::snprintf(detail, sizeof detail, "%.1f ns", r.GetAdjustedRealTime());
      hooks_.end(detail);
      if (++done_ < expected) hooks_.begin(names.at(done_));
    }
  }
  std::map<std::string, double> ns;
  std::vector<std::string> names;
  std::size_t expected = 0;

 private:
  const StepHooks& hooks_;
  std::size_t done_ = 0;
};

double at(const std::map<std::string, double>& m, const std::string& k) {
  const auto it = m.find(k);
  if (it == m.end()) throw std::logic_error("benchmark " + k + " did not report");
  return it->second;
}

}  // namespace

std::size_t kernel_benchmark_count() {
  std::size_t n = 0;
  std::size_t sets = 0;
  for (InstructionSet set : kSets) sets += runs_here(set);
  for (const auto& law : generated::catalogue) n += (find_handwritten(law.id) ? 4 : 3) + sets;
  return n;
}

std::vector<KernelFigures> benchmark_kernels(double min_time_s, const StepHooks& hooks) {
  static bool initialized = false;
  if (!initialized) {
    int argc = 1;
    char name[] = "etalon";
    char* argv[] = {name, nullptr};
    benchmark::Initialize(&argc, argv);
    initialized = true;
  }
  benchmark::ClearRegisteredBenchmarks();
  Collector collect(hooks);
  auto add = [&](const std::string& name, auto&& fn, auto... args) {
    benchmark::RegisterBenchmark(name.c_str(), fn, args...)->MinTime(min_time_s);
    collect.names.push_back(name);
  };
  std::vector<KernelFigures> figures;
  for (const auto& law : generated::catalogue) {
    KernelFigures f;
    f.law = law.id;
    f.equations = law.equations;
    f.generated_ops = law.operations;
    add("generated/" + f.law, run_kernel, law.kernel, law);
    if (const HandwrittenLaw* twin = find_handwritten(law.id)) add("handwritten/" + f.law, run_kernel, twin->kernel, law);
    const naive::NaiveKernel* n = nullptr;
    for (const auto& k : naive::kernels)
      if (std::strcmp(k.id, law.id) == 0) n = &k;
    if (!n) throw std::logic_error(std::string("no unsimplified kernel for ") + law.id);
    f.naive_ops = n->operations;
    add("naive/" + f.law, run_kernel, n->kernel, law);
    add("frontend/" + f.law, run_frontend, law);
    for (InstructionSet set : kSets)
      if (runs_here(set)) {
        add(std::string("lanes/") + to_string(set) + "/" + f.law, run_lanes, &law, set);
        f.lanes.push_back({to_string(set), lane_width(set), 0});
      }
    figures.push_back(f);
  }
  collect.expected = collect.names.size();
  hooks.begin(collect.names.front());
  benchmark::RunSpecifiedBenchmarks(&collect);
  for (KernelFigures& f : figures) {
    f.generated_ns = at(collect.ns, "generated/" + f.law);
    if (find_handwritten(f.law.c_str())) f.handwritten_ns = at(collect.ns, "handwritten/" + f.law);
    f.naive_ns = at(collect.ns, "naive/" + f.law);
    f.frontend_ns = at(collect.ns, "frontend/" + f.law);
    for (LaneFigures& l : f.lanes)
      l.ns_per_instant = at(collect.ns, "lanes/" + l.set + "/" + f.law) / static_cast<double>(kLaneInstants);
  }
  benchmark::ClearRegisteredBenchmarks();
  return figures;
}

namespace {

// The crosscheck scenario's case, as both simulators see it.
struct SimCase {
  CrosscheckScenario sc = default_scenario();
  Law law = Law::find("(5.7)-(5.12)");
  LawGains gains = regime_gains(Regime::underdamped);
  std::shared_ptr<const ProgramMotion> program = program_motion(sc);
  BodyState start;
  std::unique_ptr<LawTransient> exact;
  SimCase() {
    const ProgramSample p0 = program->at(0.0);
    const double phi = 170.0 * M_PI / 180.0;
    const Eigen::Vector3d e = sc.error_axis.normalized();
    const Eigen::Quaterniond nu0(std::cos(phi / 2), std::sin(phi / 2) * e.x(), std::sin(phi / 2) * e.y(),
                                 std::sin(phi / 2) * e.z());
    start = {(p0.lambda * nu0).normalized(), p0.omega_z + sc.initial_rate_error};
    exact = std::make_unique<LawTransient>(
        law, gains, transient_start(law, gains, start.lambda, start.omega_x, p0, law.initial_states()));
  }
  ExternalTorque disturbance() const { return sc.disturbance; }
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct Run {
  double wall_s = 0, max_error = 0;
  long count = 0;   // samples (etalon) or accepted steps (Simbody)
};

Run run_etalon(const SimCase& c, double tol) {
  const LoopSetup setup{c.law, c.gains, InertiaTensor(c.sc.inertia)};
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<LoopSample> samples = simulate_closed_loop(
      setup, *c.program, c.disturbance(), c.start, c.sc.duration, c.sc.output_interval, {tol, tol});
  Run r;
  r.wall_s = seconds_since(t0);
  for (const LoopSample& s : samples) r.max_error = std::max(r.max_error, (s.mu - c.exact->mu(s.t)).norm());
  r.count = static_cast<long>(samples.size());
  return r;
}

// The case as either engine flies it (verify/closed_loop.hpp).
ClosedLoopConfig engine_config(const SimCase& c) {
  ClosedLoopConfig cfg;
  cfg.law = c.law;
  cfg.gains = c.gains;
  cfg.inertia = c.sc.inertia;
  cfg.mass = c.sc.mass;
  cfg.program = c.program;
  cfg.disturbance = c.disturbance();
  cfg.lambda0 = c.start.lambda;
  cfg.omega_x0 = c.start.omega_x;
  cfg.duration = c.sc.duration;
  cfg.output_interval = c.sc.output_interval;
  return cfg;
}

Run run_simbody(const SimCase& c, double accuracy, bool measure_error) {
  ClosedLoopConfig cfg = engine_config(c);
  cfg.accuracy = accuracy;
  cfg.integrator = c.sc.integrator;
  cfg.report_internal_steps = false;   // only the output times reach the caller
  Run r;
  ClosedLoopObserver observer;   // none in a timed run
  if (measure_error)
    observer = [&](const ClosedLoopSample& x, bool) {
      const Eigen::Vector4d mu = c.law.error(x.lambda, x.omega_x, x.program, LawStates(x.s, x.omega0), c.gains).x;
      r.max_error = std::max(r.max_error, (mu - c.exact->mu(x.t)).norm());
    };
  const ClosedLoopStats stats = run_closed_loop(cfg, observer);
  r.wall_s = stats.wall_s;
  r.count = stats.steps;
  return r;
}

// The loosest tolerance 10^(-k/4), from 100 × target down, whose error is at most the target.
template <class F>
std::pair<double, Run> loosest_meeting(double target, F run) {
  for (int k = 0; k <= 24; ++k) {
    const double tol = 100 * target * std::pow(10.0, -k / 4.0);
    const Run r = run(tol);
    if (r.max_error <= target) return {tol, r};
  }
  throw std::runtime_error("no tolerance down to " + std::to_string(target * 1e-4) +
                           " reaches max |mu - mu_exact| <= " + std::to_string(target));
}

}  // namespace

std::vector<SimulatorFigures> benchmark_simulators(const std::vector<double>& accuracies,
                                                   const StepHooks& hooks) {
  const SimCase c;
  std::vector<SimulatorFigures> out;
  for (double target : accuracies) {
    char item[64];
    SimulatorFigures f;
    f.accuracy = target;
    std::snprintf(item, sizeof item, "etalon closed loop, max error %.0e", target);
    hooks.begin(item);
    const auto [tol, er] = loosest_meeting(target, [&](double t) { return run_etalon(c, t); });
    f.etalon_tolerance = tol;
    f.max_mu_error_etalon = er.max_error;
    f.etalon_samples = er.count;
    f.etalon_run_s = er.wall_s;
    for (int i = 0; i < 20; ++i) f.etalon_run_s = std::min(f.etalon_run_s, run_etalon(c, tol).wall_s);
    std::snprintf(item, sizeof item, "tolerance %.2e, max error %.2e", tol, er.max_error);
    hooks.end(item);
    std::snprintf(item, sizeof item, "Simbody closed loop, max error %.0e", target);
    hooks.begin(item);
    const auto [acc, sr] = loosest_meeting(target, [&](double a) { return run_simbody(c, a, true); });
    f.simbody_accuracy = acc;
    f.max_mu_error_simbody = sr.max_error;
    f.simbody_run_s = INFINITY;
    for (int i = 0; i < 3; ++i) {
      const Run r = run_simbody(c, acc, false);
      f.simbody_run_s = std::min(f.simbody_run_s, r.wall_s);
      f.simbody_steps = r.count;
    }
    std::snprintf(item, sizeof item, "accuracy %.2e, max error %.2e", acc, sr.max_error);
    hooks.end(item);
    const double ratio = f.max_mu_error_etalon / f.max_mu_error_simbody;
    f.matched = ratio <= 2 && ratio >= 0.5;
    out.push_back(f);
  }
  return out;
}

std::vector<MujocoFigures> benchmark_mujoco(const StepHooks& hooks) {
  const SimCase c;
  std::vector<MujocoFigures> out;
  for (double h : {2e-3, 1e-3, 5e-4}) {
    ClosedLoopConfig cfg = engine_config(c);
    cfg.timestep = h;
    char item[64];
    std::snprintf(item, sizeof item, "MuJoCo closed loop, h = %g s", h);
    hooks.begin(item);
    MujocoFigures f;
    f.timestep = h;
    const ClosedLoopStats measured = run_mujoco_closed_loop(cfg, [&](const ClosedLoopSample& x, bool) {
      const Eigen::Vector4d mu = c.law.error(x.lambda, x.omega_x, x.program, LawStates(x.s, x.omega0), c.gains).x;
      f.max_mu_error = std::max(f.max_mu_error, (mu - c.exact->mu(x.t)).norm());
    });
    f.steps = measured.steps;
    cfg.report_internal_steps = false;
    f.run_s = INFINITY;
    for (int i = 0; i < 3; ++i) f.run_s = std::min(f.run_s, run_mujoco_closed_loop(cfg, {}).wall_s);
    std::snprintf(item, sizeof item, "max error %.2e, %.3f s", f.max_mu_error, f.run_s);
    hooks.end(item);
    out.push_back(f);
  }
  return out;
}

OnboardLoopFigures benchmark_onboard_loop(const StepHooks& hooks) {
  const CrosscheckScenario sc = default_scenario();
  const std::shared_ptr<const ProgramMotion> program = program_motion(sc);
  const ProgramSample p0 = program->at(0.0);
  const Eigen::Quaterniond nu0(Eigen::AngleAxisd(120.0 * M_PI / 180.0, sc.error_axis.normalized()));
  const BodyState start{(p0.lambda * nu0).normalized(), p0.omega_z + sc.initial_rate_error};
  const LoopSetup setup{Law::find("(5.7)-(5.12)"), ScalarGains(1.0, 0.25), InertiaTensor(sc.inertia)};
  const ExternalTorque disturbance = sc.disturbance;
  hooks.begin("onboard loop, 300 s at 100 Hz");
  OnboardLoopFigures f;
  f.ms_per_run = INFINITY;
  for (int i = 0; i < 10; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<LoopSample> samples = simulate_onboard(setup, *program, disturbance, start, 300.0, 0.01);
    f.ms_per_run = std::min(f.ms_per_run, 1e3 * seconds_since(t0));
    f.steps = static_cast<long>(samples.size());
  }
  char detail[64];
  std::snprintf(detail, sizeof detail, "%.2f ms per run", f.ms_per_run);
  hooks.end(detail);
  return f;
}

double clock_ghz() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("cpu MHz", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return std::stod(line.substr(colon + 1)) / 1e3;
    }
  return 0;
}

double arithmetic_doubles_per_cycle() {
  return 4.0 * static_cast<double>(std::min<std::size_t>(4, lane_width(widest_instruction_set())));
}

CampaignFigures benchmark_campaign(const std::string& file, std::uint64_t runs, int threads, std::size_t lanes,
                                   int repeats, const StepHooks& hooks) {
  const CampaignFile loaded = load_campaign(file);
  CampaignFigures f;
  f.file = file, f.threads = threads, f.lanes = lanes, f.runs = runs, f.laws = loaded.campaign.laws.size();
  char item[200];
  std::snprintf(item, sizeof item, "%s, %llu runs, %d thread%s, %zu lane%s", file.c_str(),
                static_cast<unsigned long long>(runs), threads, threads == 1 ? "" : "s", lanes, lanes == 1 ? "" : "s");
  hooks.begin(item);
  f.wall_s = INFINITY;
  for (int i = 0; i < repeats; ++i)
    f.wall_s = std::min(f.wall_s, run_campaign(loaded.campaign, run_indices(runs), threads, lanes).wall_s);
  f.runs_per_s = static_cast<double>(runs * f.laws) / f.wall_s;
  std::snprintf(item, sizeof item, "%.0f runs/s", f.runs_per_s);
  hooks.end(item);
  return f;
}

StepBreakdown benchmark_sampled_step(const std::string& file, int repeats, const StepHooks& hooks) {
  const CampaignFile loaded = load_campaign(file);
  const Campaign& c = loaded.campaign;
  const RunSpec spec = build_run(c, 0, draw_run(c.seed, 0, c.dispersions, nominal_run(c.laws.at(0))));
  if (!(spec.rate_hz > 0) || spec.baseline)
    throw std::invalid_argument("the step breakdown needs a sampled campaign of a law, got " + file);
  // The parts are flown without attitude fixes and with the modelled torque alone: a run with
  // either would be split into parts that do not add up to it.
  if (spec.fix_every > 0 || spec.setup.plant.unmodelled)
    throw std::invalid_argument("the step breakdown flies no attitude fixes and no unmodelled torque, and " + file +
                                "'s run 0 has " + (spec.fix_every > 0 ? "attitude fixes" : "an unmodelled torque"));
  StepBreakdown b;
  b.file = file, b.law = spec.law_name();
  b.law_operations = spec.setup.law.operations(), b.error_operations = spec.setup.law.entry().error_operations;
  hooks.begin("sampled loop step breakdown, " + b.law);
  const double dt = 1 / spec.rate_hz;
  auto best = [repeats](auto&& f) {
    double s = INFINITY;
    for (int i = 0; i < repeats; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      f();
      s = std::min(s, seconds_since(t0));
    }
    return s;
  };
  // The run's samples (for the controller's and the plant's inputs) and its step count.
  std::vector<LoopSample> samples;
  std::vector<Eigen::Vector3d> measured;
  auto gyro_of = [&spec] { return spec.gyro.any() ? read_by(std::make_shared<GyroSensor>(spec.gyro, spec.gyro_seed)) : RateSensor(); };
  {
    const RateSensor gyro = gyro_of();
    const RateSensor recorded = [&](double t, const Eigen::Vector3d& w) {
      const Eigen::Vector3d m = gyro ? gyro(t, w) : w;
      measured.push_back(m);
      return m;
    };
    fly_onboard(spec.setup, *spec.program, spec.torque, spec.initial, spec.duration, dt, recorded,
                [&](const LoopSample& x) { samples.push_back(x); }, spec.tolerances);
  }
  b.steps = static_cast<long>(samples.size());
  const double steps = static_cast<double>(b.steps);
  b.whole_us = 1e6 * best([&] { benchmark::DoNotOptimize(fly(spec)); }) / steps;
  b.loop_us = 1e6 * best([&] {
    fly_onboard(spec.setup, *spec.program, spec.torque, spec.initial, spec.duration, dt, gyro_of(),
                [](const LoopSample& x) { benchmark::DoNotOptimize(x); }, spec.tolerances);
  }) / steps;
  b.controller_us = 1e6 * best([&] {
    OnboardController controller(spec.setup.law, spec.setup.gains, spec.setup.inertia, spec.initial.lambda);
    for (std::size_t k = 0; k < samples.size(); ++k) {
      const double t = static_cast<double>(k) * dt;
      const Eigen::Vector3d M = spec.torque(t, samples[k].lambda, samples[k].omega_x);
      if (spec.setup.torque_form == SampledTorque::mid_interval)
        benchmark::DoNotOptimize(controller.update(dt, measured[k], spec.program->at(t), spec.program->at(t + 0.5 * dt), M));
      else
        benchmark::DoNotOptimize(controller.update(dt, measured[k], spec.program->at(t), M));
    }
  }) / steps;
  b.plant_us = 1e6 * best([&] {
    PlantRate carried;
    for (std::size_t k = 0; k + 1 < samples.size(); ++k) {
      const LoopSample& x = samples[k];
      PlantState p{x.lambda.w(), x.lambda.x(), x.lambda.y(), x.lambda.z(), x.omega_x[0], x.omega_x[1], x.omega_x[2]};
      const double t = static_cast<double>(k) * dt;
      propagate_plant(spec.setup.plant_inertia(), spec.torque, x.torque, p, t, t + dt, spec.tolerances, &carried);
      benchmark::DoNotOptimize(p);
    }
  }) / steps;
  char item[96];
  std::snprintf(item, sizeof item, "%.3f us per step", b.whole_us);
  hooks.end(item);
  return b;
}

}  // namespace etalon::bench
