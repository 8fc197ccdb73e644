#include "report/report_sections.hpp"

#include "report/page_text.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace etalon::report {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;
// The runtime loop on `c` into `p`: a divergence, an exception or a non-finite deviation is the
// point's failure, never the report's.
void fly_point(SweepPoint& p, const ScenarioCase& c) {
  p.run.reset();
  p.failure.clear();
  try {
    FlownRun r = fly(c);
    if (r.diverged)
      p.failure = "diverged: " + r.diverged->message;
    else if (!std::isfinite(r.max_mu_error) || !std::isfinite(r.final_error_deg))
      p.failure = "diverged: non-finite state at t = " + number("%g", r.max_mu_error_time) + " s";
    else
      p.run = std::move(r);
  } catch (const ControllerDivergence& d) {
    p.failure = std::string("diverged: ") + d.what();
  } catch (const std::exception& e) {
    p.failure = std::string("threw: ") + e.what();
  }
}

// μ − μ_exact at every row of a run flown with a row per control step; the rows are dropped.
std::vector<Eigen::Vector4d> take_deviation(FlownRun& r) {
  std::vector<Eigen::Vector4d> d;
  d.reserve(r.samples.size());
  for (std::size_t k = 0; k < r.samples.size(); ++k) d.push_back(r.samples[k].mu - r.exact_mu[k]);
  r.samples = {};
  r.exact_mu = {};
  return d;
}

// The tumble as the first-order theory takes it.
DesignScenario design_scenario_of(const ScenarioCase& c) {
  return {c.setup.law, c.setup.inertia, c.program, c.initial, c.torque};
}

// The gyro noise's e(t) = ∂(μ − μ_exact)/∂σ at every control step of the base case, by the loop's
// central difference at σ = ±h with the noise sequence of the file's seed (GyroSensor's draws at
// σ = 1, scaled): a linearity check of the loop, not an independent theory.
std::vector<Eigen::Vector4d> noise_response(const ScenarioCase& b, double h) {
  const double dt = 1 / b.rate_hz;
  std::vector<Eigen::Vector4d> plus;
  for (const double sign : {1.0, -1.0}) {
    GyroErrors unit;
    unit.noise_rad_s = 1;
    auto gyro = std::make_shared<GyroSensor>(unit, b.gyro_seed);
    const RateSensor sensor = [gyro, step = sign * h](double t, const Eigen::Vector3d& w) {
      return (w + step * ((*gyro)(t, w) - w)).eval();
    };
    std::size_t k = 0;
    fly_onboard(b.setup, *b.program, b.torque, b.initial, b.duration, dt, sensor, [&](const LoopSample& s) {
      if (sign > 0) {
        plus.push_back(s.mu);
      } else {
        Eigen::Vector4d& d = plus.at(k);
        d = (d - s.mu) / (2 * h);
        ++k;
      }
    });
    if (sign < 0 && k != plus.size()) throw std::runtime_error("the noise runs have different lengths");
  }
  return plus;
}

// index, label, measured, predicted, own measured, own predicted (NaN where a value is missing, zero
// or not a point of the log axis).
void write_sweep(const Sweep& s, const fs::path& path) {
  std::ofstream out(path);
  out << "# index value max_mu_error first_order own_part epsilon_D  (" << s.id << ")\n";
  auto v = [](double x) { return std::isfinite(x) && x > 0 ? number("%.10e", x) : std::string("NaN"); };
  for (std::size_t k = 0; k < s.points.size(); ++k) {
    const SweepPoint& p = s.points[k];
    out << k << ' ' << p.label << ' ' << v(p.run ? p.run->max_mu_error : NAN) << ' ' << v(p.predicted) << ' '
        << v(p.run ? p.own_measured : NAN) << ' ' << v(p.own_predicted) << '\n';
  }
  if (!out) throw std::runtime_error("cannot write '" + path.string() + "'");
}

std::string sweep_plot(const Sweep& s, const std::string& title) {
  std::ostringstream g;
  const std::string data = gnuplot_file("data/" + s.id + ".dat");
  g << "reset\nset encoding utf8\nset terminal svg size 720,420 dynamic font 'sans,10'\n"
    << "set output " << gnuplot_file("plots/" + s.id + ".svg") << "\n"
    << "set title " << gp(title) << " noenhanced\n"
    << "set grid\nset key " << (s.id == "sweep_rate" ? "top right" : s.id == "sweep_torque_limit" ? "bottom left" : "top left")
    << " noenhanced\nset xlabel " << gp(s.factor) << " noenhanced\n"
    << "set ylabel 'max |μ − μ_{exact}| (log scale)'\nset logscale y\nset format y '10^{%L}'\n"
    << "set offsets 0.3, 0.3, 0, 0\n"
    << "plot " << data << " using 1:3:xticlabels(2) with linespoints lw 1.5 pt 7 title " << gp("measured")
    << ", " << data << " using 1:4 with linespoints dt 2 lw 1.5 pt 6 title "
    << gp(s.id == "sweep_gyro_noise" ? "first order (central difference of the loop: a linearity check)" : "first-order prediction");
  if (s.own)
    g << ", " << data << " using 1:5 with linespoints lw 1 pt 5 title " << gp("its own part, measured: max |μ − μ(ε = 0)|")
      << ", " << data << " using 1:6 with linespoints dt 3 lw 1 pt 4 title " << gp("its own part, predicted: ε D");
  g << "\nunset output\n";
  return g.str();
}

// t, φ (deg; NaN at zero, off the log axis) of a run's samples against its program.
void write_phi(const FlownRun& r, const ProgramMotion& program, const std::string& id, const fs::path& path) {
  std::ofstream out(path);
  out << "# t phi_deg  (" << id << ")\n";
  for (const LoopSample& s : r.samples) {
    const double phi = error_deg(s.lambda, program.at(s.t).lambda);
    out << number("%.6f", s.t) << ' ' << (phi > 0 ? number("%.10e", phi) : std::string("NaN")) << '\n';
  }
  if (!out) throw std::runtime_error("cannot write '" + path.string() + "'");
}

}  // namespace

std::optional<SweepsRun> load_sweeps(const std::string& source_root, std::vector<std::string>& inputs) {
  std::optional<SweepsRun> sweeps;
  {
    const fs::path examples = fs::path(source_root) / "examples";
    const std::string paths[] = {(examples / "tumble-179.99deg-100hz.json").string(),
                                 (examples / "saturated-slew.json").string(),
                                 (examples / "saturated-slew-designed.json").string()};
    for (const std::string& f : paths) {
      if (!fs::is_regular_file(f))
        throw std::invalid_argument("--sweeps: '" + f + "' is not a file (the source tree's examples)");
      inputs.push_back(f);
    }
    sweeps.emplace(SweepsRun{paths[0], paths[1], paths[2], load_case(paths[0]), load_case(paths[1]),
                             load_case(paths[2])});
    sweeps->base.output_interval = 1;
  }
  return sweeps;
}

void run_sweeps(SweepsRun& s, const fs::path& dir, std::string& script, const ProgressFactory& progress_to) {
  const std::clock_t start = std::clock();
  const ScenarioCase& b = s.base;
  const double dt0 = 1 / b.rate_hz;   // the file's controller (load_case: a sampled case)
  auto with = [&](auto change) {
    ScenarioCase c = b;
    change(c);
    return c;
  };
  const Eigen::Vector3d skew = Eigen::Vector3d(1, -2, 3).normalized();   // the bias' fixed axis
  const double noise_h = 1e-6;   // rad/s: 1e-3 of the noise sweep's range (see the section's text)
  s.noise_h = noise_h;

  // The first-order theory (first_order_deviation.hpp) on the control steps of the base case, and
  // the torque limit's threshold; the noise's response from the loop (noise_response).
  std::optional<FirstOrderDeviation> held, bias_e, inertia_e;
  std::vector<Eigen::Vector4d> noise_e;
  double noise_D = 0, noise_D_time = 0;
  {
    const std::clock_t theory = std::clock();
    try {
      const DesignScenario tumble = design_scenario_of(b);
      held.emplace(tumble, b.setup.gains, FirstOrderFactor::held_torque(), b.duration, dt0);
      bias_e.emplace(tumble, b.setup.gains, FirstOrderFactor::gyro_bias(skew), b.duration, dt0);
      // The plant (1 + δ) J: ΔJ = J per unit δ.
      inertia_e.emplace(tumble, b.setup.gains, FirstOrderFactor::inertia(b.setup.inertia.matrix()), b.duration, dt0);
      noise_e = noise_response(b, noise_h);
      for (std::size_t k = 0; k < noise_e.size(); ++k)
        if (noise_e[k].norm() > noise_D) noise_D = noise_e[k].norm(), noise_D_time = static_cast<double>(k) * dt0;
      if (noise_e.size() != held->deviation().size()) throw std::runtime_error("the noise runs are not on the control steps");
      const TransientPeaks peaks = transient_peaks(s.saturated.setup.gains, design_scenario_of(s.saturated));
      s.peak_torque = peaks.torque.value, s.peak_torque_time = peaks.torque.t;
      s.held_D = held->sensitivity();
    } catch (const std::exception& e) {
      s.theory_failure = e.what();
      held.reset(), bias_e.reset(), inertia_e.reset(), noise_e.clear();
    }
    s.theory_cpu_s += static_cast<double>(std::clock() - theory) / CLOCKS_PER_SEC;
  }
  const bool theory = s.theory_failure.empty();

  std::vector<std::pair<Sweep, std::vector<ScenarioCase>>> plan;
  {
    Sweep w{"sweep_rate", "controller rate, Hz", "controller rate, Hz", {}, "dt", false, NAN, NAN,
            "tangent-linear: the held torque's mean &minus;(dt/2) U&#775;"};
    std::vector<ScenarioCase> cases;
    for (double hz : {25.0, 50.0, 100.0, 200.0, 400.0}) {
      SweepPoint p;
      p.label = number("%g", hz), p.epsilon = 1 / hz;
      w.points.push_back(p);
      cases.push_back(with([&](ScenarioCase& c) { c.rate_hz = hz, c.output_interval = 1; }));
    }
    if (theory) w.D = held->sensitivity(), w.D_time = held->sensitivity_time();
    plan.emplace_back(w, cases);
  }
  for (const bool bias : {false, true}) {
    Sweep w{bias ? "sweep_gyro_bias" : "sweep_gyro_noise",
            bias ? "gyro bias |b|, rad/s" : "gyro white noise σ per sample, rad/s",
            bias ? "gyro bias |b|, rad/s" : "gyro white noise &sigma; per sample, rad/s", {},
            bias ? "|b|" : "&sigma;", true, NAN, NAN,
            bias ? "tangent-linear: the gyroscopic term J<sup>&minus;1</sup>(b &times; J&omega; + &omega; &times; Jb) and the "
                   "controller's attitude drift &theta;&#775; = b &minus; &omega; &times; &theta;"
                 : "not a theory: the loop's own central difference at &sigma; = &plusmn;" + number("%g", noise_h) +
                       " rad/s, the same noise sequence (a linearity check)"};
    std::vector<ScenarioCase> cases;
    for (double x : {0.0, 1e-5, 1e-4, 1e-3}) {
      SweepPoint p;
      p.label = number("%g", x), p.epsilon = x;
      w.points.push_back(p);
      cases.push_back(with([&](ScenarioCase& c) {
        if (bias) c.gyro.bias = x * skew;
        else c.gyro.noise_rad_s = x;
        c.output_interval = dt0;   // a row per control step: the factor's own part
      }));
    }
    if (theory) {
      if (bias) w.D = bias_e->sensitivity(), w.D_time = bias_e->sensitivity_time();
      else w.D = noise_D, w.D_time = noise_D_time;
    }
    plan.emplace_back(w, cases);
  }
  {
    Sweep w{"sweep_inertia", "plant inertia error δ, %", "plant inertia error &delta;, %", {}, "&delta;", true, NAN, NAN,
            "tangent-linear: the plant's acceleration &minus;&delta; J<sup>&minus;1</sup>(U + M) off the law's"};
    std::vector<ScenarioCase> cases;
    for (double pct : {0.0, 2.0, 5.0, 10.0, 20.0}) {
      SweepPoint p;
      p.label = number("%g", pct), p.epsilon = pct / 100;
      w.points.push_back(p);
      // The plant's principal moments scaled by (1 + δ), its principal axes kept: V diag((1 + δ) I) Vᵀ
      // = (1 + δ) J; the law keeps J (setup.inertia) as its model.
      cases.push_back(with([&](ScenarioCase& c) {
        c.setup.plant.inertia = InertiaTensor((1 + pct / 100) * b.setup.inertia.matrix());
        c.output_interval = dt0;
      }));
    }
    if (theory) w.D = inertia_e->sensitivity(), w.D_time = inertia_e->sensitivity_time();
    plan.emplace_back(w, cases);
  }
  {
    // The torque limit across its threshold, the saturated slew's start (continuous law): U_max as
    // fractions of the exact transient's peak |U_X|, and the file's own 1 N m.
    Sweep w{"sweep_torque_limit", "torque limit |U_X| ≤ U_max, N m", "torque limit |U<sub>X</sub>| &le; U<sub>max</sub>, N m",
            {}, "U<sub>max</sub>", false, NAN, NAN,
            "first order in the torque removed, f(U) = limit(U) &minus; U: zero above the exact transient's peak |U<sub>X</sub>|"};
    std::vector<ScenarioCase> cases;
    if (theory) {
      std::vector<double> limits{s.saturated.setup.plant.actuator.max_torque};
      for (double f : {0.5, 0.75, 0.9, 0.97, 0.99, 1.01, 1.5}) limits.push_back(f * s.peak_torque);
      for (double U : limits) {
        SweepPoint p;
        p.label = number("%.4g", U), p.epsilon = U;
        w.points.push_back(p);
        cases.push_back(s.saturated);
        cases.back().setup.plant.actuator.max_torque = U;
      }
      w.D = s.peak_torque, w.D_time = s.peak_torque_time;
      plan.emplace_back(w, cases);
    }
  }
  std::size_t total = 2;
  for (const auto& [w, cases] : plan) total += cases.size();
  Progress progress(progress_to, "report sweeps", total);
  for (auto& [w, cases] : plan) {
    std::vector<Eigen::Vector4d> zero;   // the ε = 0 run's μ − μ_exact at every control step
    for (std::size_t k = 0; k < cases.size(); ++k) {
      SweepPoint& p = w.points[k];
      progress.begin(w.id + " " + p.label);
      const std::clock_t run_start = std::clock();
      fly_point(p, cases[k]);
      if (w.id == "sweep_torque_limit") s.limit_cpu_s += static_cast<double>(std::clock() - run_start) / CLOCKS_PER_SEC;
      progress.end(p.run ? number("max |mu - mu_exact| %.3e", p.run->max_mu_error) : p.failure);
      if (!p.run || !theory) continue;
      const std::clock_t theory_start = std::clock();
      try {   // a prediction that cannot be formed is a missing cell, never the report's end
        if (w.id == "sweep_rate") {
          p.predicted = p.epsilon * held->sensitivity();
        } else if (w.id == "sweep_torque_limit") {
          const ActuatorLimits limits = cases[k].setup.plant.actuator;
          const FirstOrderDeviation e(design_scenario_of(cases[k]), cases[k].setup.gains,
                                      FirstOrderFactor::torque([limits](const Eigen::Vector3d& U) -> Eigen::Vector3d {
                                        bool saturated = false;
                                        return limits.limit(U, saturated) - U;
                                      }),
                                      cases[k].duration, 0.01);
          p.predicted = e.sensitivity();
        } else {
          const std::vector<Eigen::Vector4d>& e = w.id == "sweep_gyro_bias" ? bias_e->deviation()
                                                  : w.id == "sweep_inertia" ? inertia_e->deviation()
                                                                            : noise_e;
          p.predicted = first_order_max({{dt0, &held->deviation()}, {p.epsilon, &e}});
          p.own_predicted = p.epsilon * w.D;
          std::vector<Eigen::Vector4d> d = take_deviation(*p.run);
          if (k == 0) {
            zero = std::move(d);
            p.own_measured = 0;
          } else if (!zero.empty() && d.size() == zero.size()) {
            double own = 0;
            for (std::size_t j = 0; j < d.size(); ++j) own = std::max(own, (d[j] - zero[j]).norm());
            p.own_measured = own;
          }
        }
      } catch (const std::exception&) {
        p.predicted = p.own_predicted = p.own_measured = NAN;
      }
      s.theory_cpu_s += static_cast<double>(std::clock() - theory_start) / CLOCKS_PER_SEC;
    }
    write_sweep(w, dir / ("data/" + w.id + ".dat"));
    script += sweep_plot(w, w.id == "sweep_torque_limit"
                                ? "170 deg slew: max |μ − μ_exact| against the torque limit (threshold " +
                                      number("%.4g", s.peak_torque) + " N m)"
                                : "tumble from 179.99 deg: max |μ − μ_exact| against the " + w.factor);
    s.sweeps.push_back(std::move(w));
  }
  // The saturated slew and its designed twin, each its own file's duration (continuous law).
  std::string plots;
  for (auto [point, c, name, legend] :
       {std::make_tuple(&s.saturated_run, &s.saturated, "saturated", "saturated-slew (critical gains)"),
        std::make_tuple(&s.designed_run, &s.designed, "designed", "saturated-slew-designed (designed gains)")}) {
    progress.begin(std::string("sweep_slew ") + name);
    point->label = name;
    fly_point(*point, *c);
    progress.end(point->run ? number("saturated %.1f s", point->run->saturated_time) : point->failure);
    if (!point->run) continue;
    const std::string data = std::string("data/sweep_slew_") + name + ".dat";
    write_phi(*point->run, *c->program, std::string("sweep_slew ") + name, dir / data);
    plots += (plots.empty() ? "plot " : ", ") + gnuplot_file(data) + " using 1:2 with lines lw 1.5 title " + gp(legend);
  }
  script += "reset\nset encoding utf8\nset terminal svg size 720,420 dynamic font 'sans,10'\nset output " +
            gnuplot_file("plots/sweep_slew.svg") + "\nset title " +
            gp("170 deg slew, |U_X| at most 1 N m: error angle φ(t)") + " noenhanced\nset grid\nset key top right noenhanced\n"
            "set xlabel 't, s'\nset ylabel 'φ, deg (log scale)'\nset logscale y\nset format y '10^{%L}'\n" +
            (plots.empty() ? std::string("set label 1 'both runs failed: see the table' at graph 0.3, 0.5\n"
                                         "plot [0:1] [1:10] 1/0 notitle\n")
                           : plots + "\n") +
            "unset output\n";
  s.cpu_s = static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
}

}  // namespace etalon::report
