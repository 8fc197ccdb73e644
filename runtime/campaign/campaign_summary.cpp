#include "etalon/runtime/campaign/campaign_summary.hpp"

#include "etalon/runtime/flight/require.hpp"

#include <boost/math/special_functions/beta.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <system_error>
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

// The significant digits and the decimal exponent of to_chars' scientific form "d.ddde±NN".
std::pair<std::string, int> scientific_digits(const char* first, const char* last) {
  std::string digits;
  const char* p = first;
  for (; p != last && *p != 'e'; ++p)
    if (*p >= '0' && *p <= '9') digits += *p;
  int exponent = 0;
  if (p != last) std::from_chars(p + 1 + (p[1] == '+'), last, exponent);
  return {digits, exponent};
}

// Significant digits d1 d2 … dk with value d1.d2…dk · 10^exponent, in fixed notation for exponents
// −4 … 16 and scientific beyond; trailing zeros of the fraction dropped.
std::string layout(std::string digits, int exponent) {
  const std::size_t last = digits.find_last_not_of('0');
  digits.erase(last == std::string::npos ? 1 : last + 1);
  if (exponent < -4 || exponent > 16) {
    std::string out = digits.substr(0, 1);
    if (digits.size() > 1) out += "." + digits.substr(1);
    char e[16];
    std::snprintf(e, sizeof e, "e%c%02d", exponent < 0 ? '-' : '+', std::abs(exponent));
    return out + e;
  }
  if (exponent < 0) return "0." + std::string(static_cast<std::size_t>(-exponent - 1), '0') + digits;
  const auto whole = static_cast<std::size_t>(exponent) + 1;
  if (digits.size() <= whole) return digits + std::string(whole - digits.size(), '0');
  return digits.substr(0, whole) + "." + digits.substr(whole);
}

}  // namespace

std::string directed_decimal(double x, int digits, Rounding direction, int shift) {
  require_finite(x, "directed_decimal: x");
  if (digits < 1 || digits > 17)
    throw std::invalid_argument("directed_decimal: digits must be in 1 ... 17, got " + std::to_string(digits));
  if (x == 0) return "0";
  // x's exact decimal expansion: a double has at most 767 significant decimal digits.
  char buf[800];
  const auto r = std::to_chars(buf, buf + sizeof buf, std::abs(x), std::chars_format::scientific, 780);
  if (r.ec != std::errc()) throw std::logic_error("directed_decimal: to_chars failed");
  auto [all, exponent] = scientific_digits(buf, r.ptr);
  std::string kept = all.substr(0, static_cast<std::size_t>(digits));
  const bool inexact = all.find_first_not_of('0', kept.size()) != std::string::npos;
  // Down is toward zero for x > 0 and away from it for x < 0; up the other way.
  const bool away = (x < 0) == (direction == Rounding::down);
  if (away && inexact) {
    std::size_t i = kept.size();
    while (i > 0 && kept[i - 1] == '9') kept[--i] = '0';
    if (i > 0) {
      ++kept[i - 1];
    } else {  // 99…9 → 100…0: one more decade
      kept.insert(kept.begin(), '1');
      kept.pop_back();
      ++exponent;
    }
  }
  return (x < 0 ? "-" : "") + layout(kept, exponent + shift);
}

std::string shortest_decimal(double x, int shift) {
  require_finite(x, "shortest_decimal: x");
  if (x == 0) return "0";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, std::abs(x), std::chars_format::scientific);
  if (r.ec != std::errc()) throw std::logic_error("shortest_decimal: to_chars failed");
  const auto [digits, exponent] = scientific_digits(buf, r.ptr);
  return (x < 0 ? "-" : "") + layout(digits, exponent + shift);
}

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
  // (1 − C)^(1/N) ≥ p ⇔ N ≥ ln(1 − C) / ln p, decided in long double with ln p from 1 − p (exact
  // for p ≥ 1/2), so that a p within ulps of 1 (N up to 10^16) gives its N in a few steps; in
  // double the bound's rounding made the search walk N one run at a time.
  const long double log_alpha = std::log1p(-static_cast<long double>(confidence));
  const long double log_p = std::log1p(-(1.0L - static_cast<long double>(p)));
  const auto holds = [&](std::uint64_t N) { return log_alpha / static_cast<long double>(N) >= log_p; };
  auto N = static_cast<std::uint64_t>(std::max(1.0L, std::ceil(log_alpha / log_p)));
  while (N > 1 && holds(N - 1)) --N;
  while (!holds(N)) ++N;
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
  return "converged in >= " + directed_decimal(s.converged_lower_bound, 6, Rounding::down, 2) +
         " % of cases at confidence " + shortest_decimal(s.confidence, 2) +
         " % (" + std::to_string(s.flown) + " flown runs, " + std::to_string(s.flown - s.converged) + " not converged" +
         (s.refused ? ", " + std::to_string(s.refused) + " refused and not flown" : std::string()) + ")";
}

std::string plan_statement(double p, double confidence) {
  const std::uint64_t n = runs_needed(p, confidence);
  // The bound n runs give, lowered by 8 ulps (more than the error of pow and of 1/n), so that it is
  // below the exact (1 − C)^(1/n); then rounded down with the fewest digits that read back as p or
  // more. A bound within those ulps of p states p itself, rounded down (p is at most the exact
  // bound by runs_needed).
  double safe = success_lower_bound(n, n, confidence);
  for (int k = 0; k < 8; ++k) safe = std::nextafter(safe, 0.0);
  auto reads_at_least_p = [p](const std::string& d) {
    double value = 0;
    std::from_chars(d.data(), d.data() + d.size(), value);
    return value >= p;
  };
  const double from = safe >= p ? safe : p;
  int digits = 1;
  while (digits < 17 && !reads_at_least_p(directed_decimal(from, digits, Rounding::down))) ++digits;
  return "converged in >= " + directed_decimal(from, digits, Rounding::down, 2) + " % of cases at confidence " +
         shortest_decimal(confidence, 2) + " %";
}

}  // namespace etalon
