#include "etalon/runtime/campaign/law_tally.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace etalon {

std::uint64_t ordered_bits(double x) noexcept {
  std::uint64_t b = 0;
  std::memcpy(&b, &x, sizeof b);
  return (b >> 63) ? ~b : b | (std::uint64_t{1} << 63);
}

double from_ordered_bits(std::uint64_t key) noexcept {
  const std::uint64_t b = (key >> 63) ? key & ~(std::uint64_t{1} << 63) : ~key;
  double x = 0;
  std::memcpy(&x, &b, sizeof x);
  return x;
}

double summarized_settling_time(const RunResult& r) noexcept {
  return r.outcome == RunOutcome::converged ? r.settling_time : INFINITY;
}

std::array<AngleBin, 18> LawTally::bins_of_10_deg() {
  std::array<AngleBin, 18> bins{};
  for (std::size_t b = 0; b < bins.size(); ++b) bins[b].lo_deg = 10.0 * static_cast<double>(b);
  return bins;
}

namespace {

bool ranks_before(const RankedRun& a, const RankedRun& b) {
  const std::uint64_t ka = ordered_bits(a.figure), kb = ordered_bits(b.figure);
  return ka != kb ? ka > kb : a.run < b.run;
}

// `list` with `more` in it, the first `kept` by (figure descending, run ascending).
void keep_worst(std::vector<RankedRun>& list, const std::vector<RankedRun>& more, std::size_t kept) {
  list.insert(list.end(), more.begin(), more.end());
  std::sort(list.begin(), list.end(), ranks_before);
  if (list.size() > kept) list.resize(kept);
}

void keep_worst(std::vector<RankedRun>& list, RankedRun one, std::size_t kept) {
  if (list.size() == kept && !ranks_before(one, list.back())) return;
  list.insert(std::upper_bound(list.begin(), list.end(), one, ranks_before), one);
  if (list.size() > kept) list.pop_back();
}

}  // namespace

void LawTally::add(const RunResult& r) {
  ++runs;
  AngleBin& bin = phi0_bins[std::min<std::size_t>(17, static_cast<std::size_t>(std::max(0.0, r.phi0_deg) / 10))];
  ++bin.runs;
  if (r.outcome != RunOutcome::converged && (first_failures.size() < failures_kept || r.run < first_failures.back().run)) {
    const FailedRun f{r.run, r.outcome, r.phi0_deg, r.final_error_deg, r.message};
    first_failures.insert(std::upper_bound(first_failures.begin(), first_failures.end(), f,
                                           [](const FailedRun& a, const FailedRun& b) { return a.run < b.run; }),
                          f);
    if (first_failures.size() > failures_kept) first_failures.pop_back();
  }
  switch (r.outcome) {
    case RunOutcome::converged: ++converged; break;
    case RunOutcome::not_converged: ++not_converged, ++bin.failures; break;
    case RunOutcome::failed: ++failed, ++bin.failures; break;
    case RunOutcome::refused: ++refused, ++bin.refused; return;
  }
  saturated += r.saturated_time > 0;
  keep_worst(worst_settling, RankedRun{summarized_settling_time(r), r.run}, worst_kept);
  keep_worst(worst_torque, RankedRun{r.peak_torque, r.run}, worst_kept);
  keep_worst(worst_mu_error, RankedRun{r.max_mu_error, r.run}, worst_kept);
}

void LawTally::merge(const LawTally& o) {
  runs += o.runs, converged += o.converged, not_converged += o.not_converged, failed += o.failed;
  refused += o.refused, saturated += o.saturated;
  for (std::size_t b = 0; b < phi0_bins.size(); ++b) {
    phi0_bins[b].runs += o.phi0_bins[b].runs;
    phi0_bins[b].refused += o.phi0_bins[b].refused;
    phi0_bins[b].failures += o.phi0_bins[b].failures;
  }
  keep_worst(worst_settling, o.worst_settling, worst_kept);
  keep_worst(worst_torque, o.worst_torque, worst_kept);
  keep_worst(worst_mu_error, o.worst_mu_error, worst_kept);
  first_failures.insert(first_failures.end(), o.first_failures.begin(), o.first_failures.end());
  std::sort(first_failures.begin(), first_failures.end(), [](const FailedRun& a, const FailedRun& b) { return a.run < b.run; });
  if (first_failures.size() > failures_kept) first_failures.resize(failures_kept);
}

}  // namespace etalon
