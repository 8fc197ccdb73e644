#include "app/case_commands.hpp"

#include "app/case_run.hpp"
#include "app/case_scenario.hpp"
#include "app/exit_status.hpp"
#include "runtime/flight/controller_divergence.hpp"
#include "runtime/flight/quaternion.hpp"
#include "verify/crosscheck.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <stdexcept>
#include <vector>

namespace etalon::app {

namespace {

using nlohmann::json;

// Writes `path` through `path.partial`, renamed into place only when complete.
void write_atomically(const std::string& path, const std::function<void(const std::string&)>& write) {
  const std::string partial = path + ".partial";
  try {
    write(partial);
    std::filesystem::rename(partial, path);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(partial, ignored);
    throw;
  }
}

void write_json_file(const std::string& path, const json& j) {
  write_atomically(path, [&](const std::string& p) {
    std::ofstream out(p);
    if (!(out << j.dump(2) << '\n')) throw std::runtime_error("cannot write JSON file '" + p + "'");
  });
}

// An output path's directory must exist (checked before the run: the caller's mistake, exit 2).
void require_output_directory(const char* option, const std::string& path) {
  if (path.empty()) return;
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  if (!dir.empty() && !std::filesystem::is_directory(dir))
    throw std::invalid_argument(std::string(option) + " '" + path + "': directory '" + dir.string() +
                                "' does not exist");
}

json controller_json(const ScenarioCase& c) {
  return c.rate_hz > 0 ? json{{"rate_hz", c.rate_hz}} : json("continuous");
}

struct SimulateOptions {
  std::string scenario, csv, json_path;
  double duration = 0;
};

int run_simulate(const SimulateOptions& o) {
  const ScenarioCase c = load_case(o.scenario, o.duration);
  require_output_directory("--csv", o.csv);
  require_output_directory("--json", o.json_path);
  std::printf("scenario: %s\n          %s\n", o.scenario.c_str(), describe(c).c_str());
  const Law& law = c.setup.law;
  SimulatedCase run;
  try {
    run = simulate_case(c);
  } catch (const ControllerDivergence& d) {
    // A run outcome, not etalon's failure: the sampled controller met a state outside its range
    // (runtime/flight/controller_divergence.hpp). The summary says so; no CSV is written.
    std::fprintf(stderr, "simulate: %s\n", d.what());
    std::printf("simulate: %s: diverged (%s = %.6g)\n", law.id(), d.state().c_str(), d.value());
    if (!o.json_path.empty())
      write_json_file(o.json_path, {{"scenario", o.scenario}, {"law", law.id()},
                                    {"equations", law.equations()}, {"controller", controller_json(c)},
                                    {"status", "diverged"}, {"diverged_state", d.state()},
                                    {"diverged_value", d.value()}, {"message", d.what()}});
    return kCheckFailed;
  }
  const bool ok = run.passed(c.mu_tolerance);
  const char* status = ok ? "ok" : "tolerance_exceeded";

  write_atomically(o.csv, [&](const std::string& p) {
    std::FILE* f = std::fopen(p.c_str(), "w");
    if (!f) throw std::runtime_error("cannot write " + p);
    std::unique_ptr<std::FILE, int (*)(std::FILE*)> guard(f, &std::fclose);
    std::fputs("t,q0,q1,q2,q3,w1,w2,w3,s,om0,mu0,mu1,mu2,mu3,ref0,ref1,ref2,ref3,u1,u2,u3\n", f);
    for (std::size_t k = 0; k < run.samples.size(); ++k) {
      const LoopSample& x = run.samples[k];
      const Eigen::Vector4d q = to_vector4(x.lambda), ref = run.exact_mu[k];
      std::fprintf(f, "%.17g", x.t);
      for (int i = 0; i < 4; ++i) std::fprintf(f, ",%.17g", q[i]);
      for (int i = 0; i < 3; ++i) std::fprintf(f, ",%.17g", x.omega_x[i]);
      std::fprintf(f, ",%.17g,%.17g", x.s, x.omega0);
      for (int i = 0; i < 4; ++i) std::fprintf(f, ",%.17g", x.mu[i]);
      for (int i = 0; i < 4; ++i) std::fprintf(f, ",%.17g", ref[i]);
      for (int i = 0; i < 3; ++i) std::fprintf(f, ",%.17g", x.torque[i]);
      std::fputc('\n', f);
    }
    const bool failed = std::ferror(f) != 0;
    if (std::fclose(guard.release()) != 0 || failed) throw std::runtime_error("error writing " + p);
  });
  std::printf("simulate: %s, %.0f s, final error %.3e deg, max |U_X| %.4g N m, max |mu - mu_exact| %.3e "
              "(tolerance %.1e): %s\n",
              law.id(), run.end_time, run.final_error_deg, run.max_torque, run.max_mu_error, c.mu_tolerance, status);
  if (!o.json_path.empty())
    write_json_file(o.json_path, {{"scenario", o.scenario},
                                  {"law", law.id()},
                                  {"equations", law.equations()},
                                  {"controller", controller_json(c)},
                                  {"duration_s", run.end_time},
                                  {"samples", run.run_samples},
                                  {"final_error_deg", run.final_error_deg},
                                  {"max_torque", run.max_torque},
                                  {"max_mu_error", run.max_mu_error},
                                  {"max_mu_error_time", run.max_mu_error_time},
                                  {"mu_tolerance", c.mu_tolerance},
                                  {"status", status}});
  return ok ? kOk : kCheckFailed;
}

}  // namespace

CLI::App* add_simulate_command(CLI::App& app) {
  auto o = std::make_shared<SimulateOptions>();
  CLI::App* s = app.add_subcommand("simulate", "run a scenario file's case in the runtime closed loop");
  s->add_option("scenario", o->scenario, "scenario file (docs/scenario.md)")->required();
  s->add_option("--csv", o->csv, "write the samples as CSV (columns as crosscheck --csv)")->required();
  s->add_option("--json", o->json_path, "write the summary as JSON");
  s->add_option("--duration", o->duration, "simulated seconds instead of the file's")->check(CLI::PositiveNumber);
  s->callback([o] {
    int status = kOk;
    try {
      status = run_simulate(*o);
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "etalon: %s\n", e.what());
      status = kBadInput;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "etalon: internal error: %s\n", e.what());
      status = kInternalError;
    }
    if (status != kOk) throw CLI::RuntimeError(status);
  });
  return s;
}

int crosscheck_case(const std::string& scenario, const std::string& json_path,
                    const std::string& csv_dir, double duration) {
  const ScenarioCase c = load_case(scenario, duration);
  require_output_directory("--json", json_path);
  if (c.rate_hz > 0)
    std::printf("crosscheck: the Simbody loop closes the continuous law; \"controller\" (%.6g Hz) is for simulate\n",
                c.rate_hz);
  std::printf("scenario: %s\n          %s\n", scenario.c_str(), describe(c).c_str());
  const CrosscheckResult r = crosscheck_on_simbody(c);
  std::printf("%-16s %-14s %-12s %-9s %-14s %-8s %s\n", "law", "equations", "regime", "error_deg",
              "max_mu_error", "steps", "wall_s");
  std::printf("%-16s %-14s %-12s %-9.1f %-14.3e %-8ld %.2f %s\n", r.law.c_str(), r.equations.c_str(),
              r.regime.c_str(), r.initial_error_deg, r.max_mu_error, r.steps, r.wall_s,
              r.passed() ? "" : "EXCEEDS TOLERANCE");
  if (!csv_dir.empty()) {
    std::filesystem::create_directories(csv_dir);
    const std::string path = csv_dir + "/" + csv_file_name(r);
    write_atomically(path, [&](const std::string& p) { write_csv(r, p); });
  }
  if (!json_path.empty())
    write_json_file(json_path, {{"scenario", scenario},
                                {"cases", json::array({{{"law", r.law}, {"equations", r.equations},
                                                        {"reference_form", r.reference_form}, {"regime", r.regime},
                                                        {"initial_error_deg", r.initial_error_deg},
                                                        {"max_mu_error", r.max_mu_error},
                                                        {"max_mu_error_time", r.max_mu_error_time},
                                                        {"final_mu", r.final_mu}, {"duration_s", r.simulated_s},
                                                        {"wall_s", r.wall_s}, {"steps", r.steps},
                                                        {"tolerance", r.tolerance},
                                                        {"gain_structure", r.gain_structure}, {"gains", r.gain_values},
                                                        {"integrator", r.integrator},
                                                        {"status", r.passed() ? "ok" : "tolerance_exceeded"}}})}});
  std::printf("crosscheck: %s (tolerance %.1e on max |mu_sim - mu_exact| over %.0f s)\n",
              r.passed() ? "every case within tolerance" : "FAILED", r.tolerance, r.simulated_s);
  return r.passed() ? kOk : kCheckFailed;
}

}  // namespace etalon::app
