#include "etalon/runtime/scenario/flight_record.hpp"

#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/flight/require.hpp"

#include <cmath>
#include <utility>

namespace etalon {

using nlohmann::json;

namespace {

// Appends the named columns of one sample row.
class ColumnWriter {
 public:
  ColumnWriter(SampleColumns& c, std::size_t rows) : c_(c), rows_(rows) {}
  void add(std::string name, std::size_t k, double x) {
    if (k == 0) {
      c_.names.push_back(std::move(name));
      c_.values.emplace_back();
      c_.values.back().reserve(rows_);
    }
    c_.values[column_++].push_back(x);
  }
  void next_row() { column_ = 0; }

 private:
  SampleColumns& c_;
  std::size_t rows_;
  std::size_t column_ = 0;
};

const char* const q_names[] = {"q0", "q1", "q2", "q3"};
const char* const w_names[] = {"w1", "w2", "w3"};
const char* const u_names[] = {"u1", "u2", "u3"};

}  // namespace

SampleColumns sample_columns(const FlownRun& run) {
  SampleColumns c;
  ColumnWriter w(c, run.samples.size());
  const auto head = [&](std::size_t k, const LoopSample& x) {
    const Eigen::Vector4d q = to_vector4(x.lambda);
    w.add("t", k, x.t);
    for (int i = 0; i < 4; ++i) w.add(q_names[i], k, q[i]);
    for (int i = 0; i < 3; ++i) w.add(w_names[i], k, x.omega_x[i]);
  };
  for (std::size_t k = 0; k < run.samples.size(); ++k) {
    const LoopSample& x = run.samples[k];
    w.next_row();
    head(k, x);
    if (run.baseline) {
      // ν* = λ̄°∘λ on the body's integrated sign, the law's sign, φ and its linearized prediction.
      for (int i = 0; i < 4; ++i) w.add("nu" + std::to_string(i), k, x.mu[i]);
      w.add("sign", k, x.sign);
      w.add("phi_deg", k, run.phi_deg[k]);
      w.add("phi_lin_deg", k, run.predicted_phi_deg[k]);
    } else {
      w.add("s", k, x.s);
      w.add("om0", k, x.omega0);
      for (int i = 0; i < 4; ++i) w.add("mu" + std::to_string(i), k, x.mu[i]);
      for (int i = 0; i < 4; ++i) w.add("ref" + std::to_string(i), k, run.exact_mu[k][i]);
    }
    for (int i = 0; i < 3; ++i) w.add(u_names[i], k, x.torque[i]);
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
