#include "etalon/runtime/simulation/dense_figure.hpp"

#include <boost/math/tools/minima.hpp>
#include <boost/math/tools/roots.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace etalon {

double probe_step(double h) noexcept { return 1e-7 * std::max(h, 1e-6); }

FigureEnds figure_ends(const LoopInterval& interval, const SampleFigure& f, const LoopSample& start_probe,
                       const LoopSample& end_probe, double probe_h) {
  const double f0 = f(interval.start()), f1 = f(interval.end());
  return {f0, (f(start_probe) - f0) / probe_h, f1, (f1 - f(end_probe)) / probe_h};
}

FigureEnds figure_ends(const LoopInterval& interval, const SampleFigure& f) {
  const double h = probe_step(interval.end().t - interval.start().t);
  return figure_ends(interval, f, interval.along(false, h), interval.along(true, -h), h);
}

namespace {

// The cubic Hermite interpolant of the ends' values and rates at u ∈ [0, 1].
double hermite(const FigureEnds& e, double h, double u) {
  const double u2 = u * u, u3 = u2 * u;
  return (2 * u3 - 3 * u2 + 1) * e.f0 + (u3 - 2 * u2 + u) * h * e.rate0 + (-2 * u3 + 3 * u2) * e.f1 +
         (u3 - u2) * h * e.rate1;
}

}  // namespace

double interval_maximum(const LoopInterval& interval, const SampleFigure& f, const FigureEnds& e,
                        double record, double resolution, double* at_time) {
  const double t0 = interval.start().t, t1 = interval.end().t, h = t1 - t0;
  double best = e.f0, best_t = t0;
  if (e.f1 > best) best = e.f1, best_t = t1;
  // An interior maximum: the rate goes from + to − (a NaN rate refines too: the ends cannot tell).
  const bool interior = !(e.rate0 <= 0) && !(e.rate1 >= 0) && h > 0;
  if (interior) {
    double estimate = best;
    for (int k = 1; k < 16; ++k) estimate = std::max(estimate, hermite(e, h, k / 16.0));
    const double bar = std::max(std::max(record, best), resolution);
    // The margin covers the interpolant's error, (h ω)^4/384 of the figure's scale at worst.
    if (!(estimate < bar - 1e-3 * std::abs(bar))) {
      std::uintmax_t iterations = 100;
      const auto r = boost::math::tools::brent_find_minima([&](double t) { return -f(interval.at(t)); }, t0, t1,
                                                           45, iterations);
      if (-r.second > best) best = -r.second, best_t = r.first;
    }
  }
  if (at_time) *at_time = best_t;
  return best;
}

double interval_crossing(const LoopInterval& interval, const SampleFigure& f, double level, double lo, double hi) {
  auto g = [&](double t) {
    const LoopSample s = t == interval.start().t ? interval.start() : t == interval.end().t ? interval.end() : interval.at(t);
    return f(s) - level;
  };
  const double g_lo = g(lo), g_hi = g(hi);
  if (!(g_lo > 0) || !(g_hi <= 0)) return hi;  // not bracketed on the extension: the later end
  if (g_hi == 0) return hi;
  std::uintmax_t iterations = 100;
  const auto r = boost::math::tools::toms748_solve(g, lo, hi, g_lo, g_hi, boost::math::tools::eps_tolerance<double>(50),
                                                   iterations);
  return r.second;  // the side at or under the level
}

double interval_crossing(const LoopInterval& interval, const SampleFigure& f, double level) {
  return interval_crossing(interval, f, level, interval.start().t, interval.end().t);
}

}  // namespace etalon
