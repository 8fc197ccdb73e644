#pragma once
// What a law's runs say that adds up: the counts, the φ0 bins, the runs with the largest figures and
// the first runs that did not converge. A tally of some runs merged with a tally of others is the
// tally of all of them, whatever the order (each kept list is a fixed order of (figure, run index)),
// so shards and ranks tally apart and a merge gives one process's figures. Its size does not grow
// with the runs: the percentiles, which need every value, come from the run table
// (exact_percentiles.hpp).
#include "etalon/runtime/campaign/run_outcome.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace etalon {

// One 10° bin of φ0: [lo_deg, lo_deg + 10).
struct AngleBin {
  double lo_deg = 0;
  std::uint64_t runs = 0, refused = 0, failures = 0;  // failures: flown, not converged or failed
};

// A run with its figure, for the lists of the worst runs.
struct RankedRun {
  double figure = 0;
  std::uint64_t run = 0;
};

// A run that did not converge, as the summary lists it.
struct FailedRun {
  std::uint64_t run = 0;
  RunOutcome outcome = RunOutcome::refused;
  double phi0_deg = 0, final_error_deg = 0;
  std::string message;
};

struct LawTally {
  static constexpr std::size_t worst_kept = 5;      // runs per worst list
  static constexpr std::size_t failures_kept = 20;  // first runs that did not converge
  std::uint64_t runs = 0, converged = 0, not_converged = 0, failed = 0, refused = 0;
  std::uint64_t saturated = 0;  // flown runs whose actuators saturated at some time
  std::array<AngleBin, 18> phi0_bins = bins_of_10_deg();
  // The flown runs with the largest figure, largest first, ties by the smaller run index: the
  // settling time (a run that did not converge counts as never settling), the peak torque, the
  // deviation from the exact transient.
  std::vector<RankedRun> worst_settling, worst_torque, worst_mu_error;
  std::vector<FailedRun> first_failures;  // by run index, the first failures_kept

  std::uint64_t flown() const noexcept { return runs - refused; }
  void add(const RunResult& r);
  void merge(const LawTally& other);
  static std::array<AngleBin, 18> bins_of_10_deg();
};

// The settling time a run is ranked and summarized by: its own if it converged, infinite otherwise.
double summarized_settling_time(const RunResult& r) noexcept;

// The total order of figures the tally and the percentiles use: a double's bits mapped so that
// unsigned order is numeric order (−∞ < … < −0 < +0 < … < +∞; a NaN above +∞).
std::uint64_t ordered_bits(double x) noexcept;
double from_ordered_bits(std::uint64_t key) noexcept;

}  // namespace etalon
