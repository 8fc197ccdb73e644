#include "etalon/runtime/campaign/campaign_summary.hpp"

#include "etalon/runtime/flight/require.hpp"

#include <boost/math/special_functions/beta.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <utility>

namespace etalon {

namespace {

void require_probability(double x, const char* name) {
  if (!(x > 0 && x < 1)) throw std::invalid_argument(std::string(name) + " must be in (0, 1), got " + format_number(x));
}

// The indices of up to `n` runs with the largest key (ties: the smaller run index first).
template <class Key>
std::vector<std::uint64_t> worst(const std::vector<RunResult>& runs, Key key, std::size_t n = 5) {
  std::vector<const RunResult*> flown;
  for (const RunResult& r : runs)
    if (r.flown()) flown.push_back(&r);
  std::stable_sort(flown.begin(), flown.end(), [&](const RunResult* a, const RunResult* b) { return key(*a) > key(*b); });
  std::vector<std::uint64_t> out;
  for (std::size_t i = 0; i < flown.size() && i < n; ++i) out.push_back(flown[i]->run);
  return out;
}

std::string percent(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", 100 * x);
  return buf;
}

}  // namespace

Percentiles percentiles(std::vector<double> values) {
  Percentiles p;
  p.count = values.size();
  if (values.empty()) return p;
  std::sort(values.begin(), values.end());
  const double n = static_cast<double>(values.size());
  for (std::size_t i = 0; i < Percentiles::levels.size(); ++i) {
    const double rank = std::ceil(Percentiles::levels[i] / 100 * n - 1e-9);
    const auto k = static_cast<std::size_t>(std::clamp(rank, 1.0, n)) - 1;
    p.values[i] = values[k];
  }
  return p;
}

double success_lower_bound(std::uint64_t trials, std::uint64_t successes, double confidence) {
  require_probability(confidence, "confidence");
  if (successes > trials) throw std::invalid_argument("successes exceed trials");
  if (successes == 0) return 0;
  if (successes == trials) return std::pow(1 - confidence, 1 / static_cast<double>(trials));
  return boost::math::ibeta_inv(static_cast<double>(successes), static_cast<double>(trials - successes + 1), 1 - confidence);
}

std::uint64_t runs_needed(double p, double confidence) {
  require_probability(p, "p");
  require_probability(confidence, "confidence");
  // (1 − C)^(1/N) ≥ p ⇔ N ≥ ln(1 − C) / ln p.
  const double n = std::log1p(-confidence) / std::log(p);
  auto N = static_cast<std::uint64_t>(std::ceil(n - 1e-9));
  while (N > 1 && success_lower_bound(N - 1, N - 1, confidence) >= p) --N;
  while (success_lower_bound(N, N, confidence) < p) ++N;
  return N;
}

LawSummary summarize(const std::vector<RunResult>& runs, double confidence) {
  require_probability(confidence, "confidence");
  LawSummary s;
  s.confidence = confidence;
  s.phi0_bins.resize(18);
  for (std::size_t b = 0; b < s.phi0_bins.size(); ++b) s.phi0_bins[b].lo_deg = 10.0 * static_cast<double>(b);
  std::vector<double> settling, rate, torque, mu, final_error, saturated, predicted, deviation, switches;
  for (const RunResult& r : runs) {
    ++s.runs;
    AngleBin& bin = s.phi0_bins[std::min<std::size_t>(17, static_cast<std::size_t>(std::max(0.0, r.phi0_deg) / 10))];
    ++bin.runs;
    switch (r.outcome) {
      case RunOutcome::converged: ++s.converged; break;
      case RunOutcome::not_converged: ++s.not_converged, ++bin.failures; break;
      case RunOutcome::failed: ++s.failed, ++bin.failures; break;
      case RunOutcome::refused: ++s.refused, ++bin.refused; continue;
    }
    ++s.flown;
    settling.push_back(r.outcome == RunOutcome::converged ? r.settling_time : INFINITY);
    rate.push_back(r.peak_rate);
    torque.push_back(r.peak_torque);
    mu.push_back(r.max_mu_error);
    final_error.push_back(r.final_error_deg);
    saturated.push_back(r.saturated_time);
    predicted.push_back(r.predicted_settling_time);
    deviation.push_back(r.max_phi_deviation_deg);
    switches.push_back(static_cast<double>(r.sign_switches));
    s.saturated += r.saturated_time > 0;
  }
  s.converged_fraction = s.flown ? static_cast<double>(s.converged) / static_cast<double>(s.flown) : 0;
  s.settling_time = percentiles(std::move(settling));
  s.peak_rate = percentiles(std::move(rate));
  s.peak_torque = percentiles(std::move(torque));
  s.max_mu_error = percentiles(std::move(mu));
  s.final_error_deg = percentiles(std::move(final_error));
  s.saturated_time = percentiles(std::move(saturated));
  s.predicted_settling_time = percentiles(std::move(predicted));
  s.max_phi_deviation_deg = percentiles(std::move(deviation));
  s.sign_switches = percentiles(std::move(switches));
  s.worst_settling = worst(runs, [](const RunResult& r) {
    return r.outcome == RunOutcome::converged ? r.settling_time : INFINITY;
  });
  s.worst_torque = worst(runs, [](const RunResult& r) { return r.peak_torque; });
  s.worst_mu_error = worst(runs, [](const RunResult& r) { return r.max_mu_error; });
  s.converged_lower_bound = s.flown ? success_lower_bound(s.flown, s.converged, confidence) : 0;
  return s;
}

std::string reviewer_statement(const LawSummary& s) {
  return "converged in >= " + percent(s.converged_lower_bound) + " % of cases at confidence " + percent(s.confidence) +
         " % (" + std::to_string(s.flown) + " flown runs, " + std::to_string(s.flown - s.converged) + " not converged" +
         (s.refused ? ", " + std::to_string(s.refused) + " refused and not flown" : std::string()) + ")";
}

}  // namespace etalon
