#include "etalon/runtime/scenario/flight_record.hpp"

#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/flight/require.hpp"

#include <cmath>
#include <utility>
#include <vector>

namespace etalon {

using nlohmann::json;

SampleColumns sample_columns(const FlownRun& run) {
  SampleColumns c;
  c.names = {"t", "q0", "q1", "q2", "q3", "w1", "w2", "w3"};
  // A baseline: ν* = λ̄°∘λ on the body's integrated sign, the law's sign, φ and its linearized
  // prediction; a paper law: its states, its error variable and the exact transient.
  const std::vector<std::string> middle =
      run.baseline ? std::vector<std::string>{"nu0", "nu1", "nu2", "nu3", "sign", "phi_deg", "phi_lin_deg"}
                   : std::vector<std::string>{"s", "om0", "mu0", "mu1", "mu2", "mu3", "ref0", "ref1", "ref2", "ref3"};
  c.names.insert(c.names.end(), middle.begin(), middle.end());
  c.names.insert(c.names.end(), {"u1", "u2", "u3"});
  c.values.assign(c.names.size(), {});
  for (auto& column : c.values) column.reserve(run.samples.size());
  for (std::size_t k = 0; k < run.samples.size(); ++k) {
    const LoopSample& x = run.samples[k];
    const Eigen::Vector4d q = to_vector4(x.lambda);
    std::size_t i = 0;
    const auto put = [&](double v) { c.values[i++].push_back(v); };
    put(x.t);
    for (int j = 0; j < 4; ++j) put(q[j]);
    for (int j = 0; j < 3; ++j) put(x.omega_x[j]);
    if (run.baseline) {
      for (int j = 0; j < 4; ++j) put(x.mu[j]);
      put(x.sign);
      put(run.phi_deg[k]);
      put(run.predicted_phi_deg[k]);
    } else {
      put(x.s);
      put(x.omega0);
      for (int j = 0; j < 4; ++j) put(x.mu[j]);
      for (int j = 0; j < 4; ++j) put(run.exact_mu[k][j]);
    }
    for (int j = 0; j < 3; ++j) put(x.torque[j]);
  }
  return c;
}

std::optional<RunDivergence> reported_divergence(const FlownRun& r) {
  if (r.diverged) return r.diverged;
  const auto not_finite = [&](const std::string& what) {
    return RunDivergence{what, std::nullopt, r.end_time, "the loop's " + what + " is not finite: the run did not stay finite", ""};
  };
  const std::pair<const char*, double> figures[] = {{"final_error_deg", r.final_error_deg},
                                                     {"max_torque", r.max_torque},
                                                     {"max_mu_error", r.max_mu_error},
                                                     {"end_time", r.end_time}};
  for (const auto& [name, x] : figures)
    if (!std::isfinite(x)) return not_finite(name);
  for (const LoopSample& s : r.samples)
    if (!s.lambda.coeffs().allFinite() || !s.omega_x.allFinite() || !std::isfinite(s.s) ||
        !std::isfinite(s.omega0) || !s.torque.allFinite() || !s.mu.allFinite())
      return not_finite("the sample at t = " + format_number(s.t));
  for (const Eigen::Vector4d& m : r.exact_mu)
    if (!m.allFinite()) return not_finite("exact transient");
  return std::nullopt;
}

json controller_json(const RunSpec& spec) {
  if (spec.rate_hz > 0 && spec.setup.torque_form == SampledTorque::mid_interval)  // the default form is not echoed
    return json{{"rate_hz", spec.rate_hz}, {"torque", "mid_interval"}};
  return spec.rate_hz > 0 ? json{{"rate_hz", spec.rate_hz}} : json("continuous");
}

json divergence_json(const RunSpec& spec, const RunDivergence& d) {
  json j = {{"scenario", spec.path}, {"law", spec.law_name()}, {"equations", spec.law_equations()},
            {"controller", controller_json(spec)}, {"status", "diverged"}, {"diverged_state", d.state},
            {"diverged_time_s", d.time}, {"message", d.message},
            {"likely_cause", d.likely_cause.empty() ? json(nullptr) : json(d.likely_cause)}};
  if (spec.baseline) j["baseline"] = true;
  if (d.value && std::isfinite(*d.value)) j["diverged_value"] = *d.value;
  return j;
}

double settled_time(const FlownRun& r) noexcept { return std::isfinite(r.settling_time) ? r.settling_time : r.end_time; }

json flight_record_json(const RunSpec& spec, const FlownRun& run) {
  if (const auto d = reported_divergence(run)) return divergence_json(spec, *d);
  if (spec.baseline)
    return {{"scenario", spec.path},
            {"law", spec.law_name()},
            {"equations", spec.law_equations()},
            {"baseline", true},
            {"prediction", "small-angle linearization (not an exact transient)"},
            {"zeta", spec.baseline->zeta},
            {"omega_n", spec.baseline->omega_n},
            {"hysteresis", spec.baseline->baseline().has_hysteresis() ? json(spec.baseline->hysteresis) : json(nullptr)},
            {"controller", controller_json(spec)},
            {"duration_s", run.end_time},
            {"samples", run.run_samples},
            {"final_error_deg", run.final_error_deg},
            {"max_torque", run.max_torque},
            {"settle_deg", baseline_settle_deg},
            {"settling_time_s", settled_time(run)},
            {"predicted_settling_time_s", run.predicted_settling_time},
            {"max_phi_deviation_deg", run.max_phi_deviation_deg},
            {"sign_switches", run.sign_switches},
            {"saturated_s", run.saturated_time},
            {"status", "ok"}};
  return {{"scenario", spec.path},
          {"law", spec.law_name()},
          {"equations", spec.law_equations()},
          {"controller", controller_json(spec)},
          {"duration_s", run.end_time},
          {"samples", run.run_samples},
          {"final_error_deg", run.final_error_deg},
          {"max_torque", run.max_torque},
          {"max_mu_error", run.max_mu_error},
          {"max_mu_error_time", run.max_mu_error_time},
          {"saturated_s", run.saturated_time},
          {"mu_tolerance", spec.mu_tolerance},
          {"status", run.passed(spec.mu_tolerance) ? "ok" : "tolerance_exceeded"}};
}

}  // namespace etalon
