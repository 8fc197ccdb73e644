#include "etalon/runtime/campaign/controller_rate.hpp"

#include "etalon/runtime/flight/require.hpp"
#include "etalon/runtime/scenario/fly.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <stdexcept>

namespace etalon {

RateFound required_controller_rate(const RunSpec& run, const RateSearch& search) {
  require_positive(search.tolerance, "tolerance");
  require_positive(search.min_hz, "min_hz");
  if (!(search.max_hz >= search.min_hz && std::isfinite(search.max_hz)))
    throw std::invalid_argument("max_hz must be finite and >= min_hz, got " + format_number(search.max_hz));
  if (run.baseline) throw std::invalid_argument("the controller rate is the OnboardController's; " + run.law_name() + " is a baseline");
  RateFound found;
  FlyOptions figures_only;
  figures_only.keep_rows = false;
  auto deviation = [&](double hz) -> double {
    ++found.runs;
    RunSpec at = run;
    at.rate_hz = hz;
    at.output_interval = std::min(at.duration, 1 / hz);  // no rows are kept; one control step
    try {
      const FlownRun flown = fly(at, figures_only);
      return flown.diverged || std::isnan(flown.max_mu_error) ? INFINITY : flown.max_mu_error;
    } catch (const std::exception&) {
      return INFINITY;  // refused (the dt bound at the start): not within the tolerance
    }
  };
  double hi = std::ceil(search.max_hz), lo = std::max(1.0, std::floor(search.min_hz));
  double dev_hi = deviation(hi);
  if (!(dev_hi <= search.tolerance))
    throw std::invalid_argument("no controller rate up to " + format_number(hi) + " Hz keeps max |mu - mu_exact| within " +
                                format_number(search.tolerance) + ": " + format_number(dev_hi) + " at " + format_number(hi) + " Hz");
  double dev_lo = deviation(lo);
  if (dev_lo <= search.tolerance) {
    found.rate_hz = lo, found.deviation = dev_lo;
    found.deviation_below = lo > 1 ? deviation(lo - 1) : INFINITY;
    return found;
  }
  while (hi - lo > 1) {  // deviation(lo) > tolerance >= deviation(hi)
    const double mid = std::floor(0.5 * (lo + hi));
    const double d = deviation(mid);
    if (d <= search.tolerance) hi = mid, dev_hi = d;
    else lo = mid, dev_lo = d;
  }
  found.rate_hz = hi, found.deviation = dev_hi, found.deviation_below = dev_lo;
  return found;
}

}  // namespace etalon
