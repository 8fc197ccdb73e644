#pragma once
// What a campaign's runs of one law say, and the statement a reviewer signs: "converged in at
// least p of cases at confidence C", p the one-sided Clopper–Pearson lower bound on the converged
// probability from the flown runs (order statistics: with no failure in N runs p = (1 − C)^(1/N)).
#include "etalon/runtime/campaign/run_outcome.hpp"
#include "etalon/runtime/campaign/law_tally.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace etalon {

// Nearest-rank percentiles (the value of rank ⌈q n⌉ among the n sorted values) of one figure.
struct Percentiles {
  static constexpr std::array<double, 5> levels{50, 90, 99, 99.865, 100};
  // At `levels`; INFINITY where the rank falls on an infinite value; NaN without values (count 0:
  // no run gave the figure, and no number stands for it).
  std::array<double, 5> values{NAN, NAN, NAN, NAN, NAN};
  std::uint64_t count = 0;          // values it was taken over
};
Percentiles percentiles(std::vector<double> values);

struct LawSummary {
  std::uint64_t runs = 0, flown = 0, converged = 0, not_converged = 0, failed = 0, refused = 0;
  double converged_fraction = 0;  // converged / flown (0 when nothing flew)
  // Over the flown runs: settling_time (INFINITY for a run that never settled), peak_rate,
  // peak_torque, max_mu_error, final_error_deg.
  Percentiles settling_time, peak_rate, peak_torque, max_mu_error, final_error_deg, saturated_time;
  // The law's own prediction of its settling (RunResult::predicted_settling_time) and the deviation
  // of the flown φ from the predicted one; the sign switches of a baseline.
  Percentiles predicted_settling_time, max_phi_deviation_deg, sign_switches;
  std::uint64_t saturated = 0;  // flown runs whose actuators saturated at some time
  // Up to 5 runs each: the not-converged or failed ones, then the slowest to settle; the largest
  // peak torques; the largest deviations from the exact transient.
  std::vector<std::uint64_t> worst_settling, worst_torque, worst_mu_error;
  double confidence = 0.9;
  double converged_lower_bound = 0;  // p of the statement
  std::vector<AngleBin> phi0_bins;   // 18 bins of 10°, 0 … 180°
  std::vector<FailedRun> first_failures;  // the first runs (by index) that did not converge
};

// The figures of a flown run the summary takes percentiles of, in LawSummary's order:
// settling_time (summarized_settling_time), peak_rate, peak_torque, max_mu_error, final_error_deg,
// saturated_time, predicted_settling_time, max_phi_deviation_deg, sign_switches.
inline constexpr std::size_t summarized_figures = 9;
std::array<double, summarized_figures> summarized_values(const RunResult& r) noexcept;

// The summary of the runs a tally counted, with the percentiles of their summarized_values (one per
// figure, over the flown runs). confidence in (0, 1), else std::invalid_argument.
LawSummary summarize(const LawTally& tally, const std::vector<Percentiles>& figures, double confidence);
// The same of runs held in memory (percentiles by sorting).
LawSummary summarize(const std::vector<RunResult>& runs, double confidence);

// The one-sided lower confidence bound on a success probability from `successes` in `trials`
// (Clopper–Pearson: the (1 − C) quantile of Beta(successes, trials − successes + 1)).
double success_lower_bound(std::uint64_t trials, std::uint64_t successes, double confidence);

// The smallest N with (1 − C)^(1/N) ≥ p: runs without failure needed to state "≥ p at
// confidence C" (1 705 for p = 0.99865, C = 0.9). p, C in (0, 1), else std::invalid_argument.
std::uint64_t runs_needed(double p, double confidence);

// A bound as printed: x·10^shift in decimal with at most `digits` significant digits (1 … 17),
// rounded from x's exact binary value down (toward −∞: a lower bound) or up (toward +∞: an upper
// bound), so the printed figure never claims more than the computed one; trailing zeros dropped,
// fixed notation as %g chooses it. 0.9997698 with 6 digits, shift 2: "99.9769" down, "99.977" up
// (%.6g rounds to the nearest: "99.977", which overstates a lower bound). x finite, else
// std::invalid_argument.
enum class Rounding { down, up };
std::string directed_decimal(double x, int digits, Rounding direction, int shift = 0);

// The shortest decimal that reads back as x, times 10^shift: an input echoed as it was given
// (0.95 → "95" with shift 2, where the double is 0.9499999999999999556); never "100" for x < 1.
std::string shortest_decimal(double x, int shift = 0);

// "converged in >= 99.9769 % of cases at confidence 90 % (N flown runs, F not converged)": the
// lower bound rounded down at 6 significant digits, the confidence as given.
std::string reviewer_statement(const LawSummary& s);

// What `runs_needed(p, C)` runs without failure state: "converged in >= P % of cases at confidence
// C %", P the lower bound those runs give, rounded down with the fewest digits that still read as
// at least p (0.99865 → "99.865"; 0.999999999999 → "99.9999999999", never "100").
std::string plan_statement(double p, double confidence);

}  // namespace etalon
