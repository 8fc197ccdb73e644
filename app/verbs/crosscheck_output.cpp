#include "app/verbs/crosscheck_output.hpp"

#include <cstdio>
#include <stdexcept>

namespace etalon::app {

using nlohmann::json;

EngineChoice engine_choice(const std::string& value) {
  if (value == "all") return EngineChoice{true, Engine::simbody};
  if (const auto e = engine_named(value)) return EngineChoice{false, *e};
  throw std::invalid_argument("--engine: must be simbody, mujoco or all, got '" + value + "'");
}

json engine_json(const CrosscheckResult& r) {
  json row = {{"law", r.law}, {"equations", r.equations}, {"reference_form", r.reference_form},
              {"regime", r.regime}, {"initial_error_deg", r.initial_error_deg},
              {"engine", r.engine}, {"max_mu_error", r.max_mu_error}, {"max_mu_error_time", r.max_mu_error_time},
              {"final_mu", r.final_mu},
              {"duration_s", r.simulated_s},   // simulated seconds
              {"wall_s", r.wall_s}, {"steps", r.steps}, {"tolerance", r.tolerance},
              {"gain_structure", r.gain_structure}, {"gains", r.gain_values},
              {"integrator", r.integrator}, {"status", r.passed() ? "ok" : "tolerance_exceeded"}};
  if (r.gain_structure == "scalar") row["p0"] = r.gain_values.at(0), row["q0"] = r.gain_values.at(1);
  return row;
}

json agreement_json(const EngineAgreement& a) {
  return {{"engines", {a.first, a.second}}, {"rows", a.rows},
          {"max_mu_difference", a.max_mu_difference}, {"max_mu_difference_time", a.max_mu_difference_time},
          {"max_lambda_difference", a.max_lambda_difference}, {"max_rate_difference", a.max_rate_difference},
          {"mu_difference_bound", a.mu_difference_bound}, {"tolerance", a.tolerance},
          {"status", a.passed() ? "ok" : "tolerance_exceeded"}};
}

json runtime_json(const RuntimeLoopFigure& r, double tolerance) {
  json j = {{"max_mu_error", r.max_mu_error}, {"max_mu_error_time", r.max_mu_error_time}, {"samples", r.samples},
            {"status", r.divergence.empty() ? (r.passed(tolerance) ? "ok" : "tolerance_exceeded") : "diverged"}};
  if (!r.divergence.empty()) j["divergence"] = r.divergence;
  return j;
}

json every_engine_json(const EveryEngineCrosscheck& r) {
  const CrosscheckResult& s = r.simbody;
  json row = {{"law", s.law}, {"equations", s.equations}, {"reference_form", s.reference_form},
              {"regime", s.regime}, {"initial_error_deg", s.initial_error_deg}, {"duration_s", s.simulated_s},
              {"tolerance", r.tolerance}, {"gain_structure", s.gain_structure}, {"gains", s.gain_values},
              {"runtime", runtime_json(r.runtime, r.tolerance)}, {"simbody", engine_json(r.simbody)},
              {"mujoco", engine_json(r.mujoco)}, {"simbody_vs_mujoco", agreement_json(r.agreement)},
              {"status", r.passed() ? "ok" : "tolerance_exceeded"}};
  return row;
}

void print_every_engine_header() {
  std::printf("%-16s %-14s %-14s %-9s %-12s %-12s %-12s %-12s %s\n", "law", "equations", "regime", "error_deg",
              "runtime", "simbody", "mujoco", "sb_vs_mj", "(max |mu - mu_exact|; |mu_sb - mu_mj| at the rows)");
}

void print_every_engine_line(const EveryEngineCrosscheck& r) {
  const CrosscheckResult& s = r.simbody;
  std::printf("%-16s %-14s %-14s %-9.1f %-12.3e %-12.3e %-12.3e %-12.3e %s\n", s.law.c_str(), s.equations.c_str(),
              s.regime.c_str(), s.initial_error_deg, r.runtime.max_mu_error, r.simbody.max_mu_error,
              r.mujoco.max_mu_error, r.agreement.max_mu_difference, r.passed() ? "" : "EXCEEDS TOLERANCE");
}

}  // namespace etalon::app
