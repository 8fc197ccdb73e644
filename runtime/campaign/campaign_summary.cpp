#include "etalon/runtime/campaign/campaign_summary.hpp"

#include "etalon/runtime/campaign/exact_percentiles.hpp"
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
  for (std::size_t i = 0; i < Percentiles::levels.size(); ++i) {
    p.values[i] = values[nearest_rank(Percentiles::levels[i], p.count) - 1];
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

std::array<double, summarized_figures> summarized_values(const RunResult& r) noexcept {
  return {summarized_settling_time(r), r.peak_rate, r.peak_torque, r.max_mu_error, r.final_error_deg,
          r.saturated_time, r.predicted_settling_time, r.max_phi_deviation_deg, static_cast<double>(r.sign_switches)};
}

LawSummary summarize(const LawTally& t, const std::vector<Percentiles>& figures, double confidence) {
  require_probability(confidence, "confidence");
  if (figures.size() != summarized_figures)
    throw std::invalid_argument("summarize: " + std::to_string(figures.size()) + " figures' percentiles, expected " +
                                std::to_string(summarized_figures));
  LawSummary s;
  s.confidence = confidence;
  s.runs = t.runs, s.flown = t.flown(), s.converged = t.converged, s.not_converged = t.not_converged;
  s.failed = t.failed, s.refused = t.refused, s.saturated = t.saturated;
  s.phi0_bins.assign(t.phi0_bins.begin(), t.phi0_bins.end());
  s.converged_fraction = s.flown ? static_cast<double>(s.converged) / static_cast<double>(s.flown) : 0;
  Percentiles* const order[summarized_figures] = {&s.settling_time, &s.peak_rate, &s.peak_torque,
                                                  &s.max_mu_error, &s.final_error_deg, &s.saturated_time,
                                                  &s.predicted_settling_time, &s.max_phi_deviation_deg, &s.sign_switches};
  for (std::size_t k = 0; k < summarized_figures; ++k) {
    if (figures[k].count != s.flown)
      throw std::invalid_argument("summarize: percentiles over " + std::to_string(figures[k].count) + " values for " +
                                  std::to_string(s.flown) + " flown runs");
    *order[k] = figures[k];
  }
  const auto runs_of = [](const std::vector<RankedRun>& ranked) {
    std::vector<std::uint64_t> out;
    for (const RankedRun& r : ranked) out.push_back(r.run);
    return out;
  };
  s.worst_settling = runs_of(t.worst_settling);
  s.worst_torque = runs_of(t.worst_torque);
  s.worst_mu_error = runs_of(t.worst_mu_error);
  s.first_failures = t.first_failures;
  s.converged_lower_bound = s.flown ? success_lower_bound(s.flown, s.converged, confidence) : 0;
  return s;
}

LawSummary summarize(const std::vector<RunResult>& runs, double confidence) {
  require_probability(confidence, "confidence");
  LawTally tally;
  std::vector<std::vector<double>> values(summarized_figures);
  for (const RunResult& r : runs) {
    tally.add(r);
    if (!r.flown()) continue;
    const auto v = summarized_values(r);
    for (std::size_t k = 0; k < summarized_figures; ++k) values[k].push_back(v[k]);
  }
  std::vector<Percentiles> figures;
  for (auto& v : values) figures.push_back(percentiles(std::move(v)));
  return summarize(tally, figures, confidence);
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
