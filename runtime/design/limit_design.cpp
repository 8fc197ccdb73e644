#include "etalon/runtime/design/limit_design.hpp"

#include "etalon/runtime/flight/require.hpp"

#include <boost/math/tools/minima.hpp>
#include <boost/math/tools/toms748_solve.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <vector>

namespace etalon {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void require_bound(double bound, const char* name) {
  if (std::isnan(bound) || !(bound > 0))
    throw std::invalid_argument(std::string(name) + " must be > 0 (inf: no limit), got " +
                                format_number(bound));
}

std::string fixed(double x, int digits = 4) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, x);
  return buf;
}

std::string limit_text(const PredictedFigures& f, const Limits& l) {
  std::string out;
  auto add = [&](const char* name, double peak, double bound, const char* unit) {
    if (!std::isfinite(bound)) return;
    if (!out.empty()) out += ", ";
    out += std::string(name) + " " + fixed(peak) + " " + unit + (peak <= bound ? " <= " : " > ") +
           "limit " + fixed(bound);
  };
  add("peak rate", f.peak_rate, l.max_rate, "rad/s");
  add("peak accel", f.peak_accel, l.max_accel, "rad/s^2");
  add("peak torque", f.peak_torque, l.max_torque, "N m");
  return out;
}

// Σ max(0, peak_i/bound_i − 1): how far a design is outside the limits altogether.
double excess(const PredictedFigures& f, const Limits& l) {
  return std::max(0.0, f.peak_rate / l.max_rate - 1) + std::max(0.0, f.peak_accel / l.max_accel - 1) +
         std::max(0.0, f.peak_torque / l.max_torque - 1);
}

// Nearer the limits: the smaller worst ratio; among (nearly) equal worst ratios, as when a bound
// below a gain-independent start value dominates, the smaller total excess.
bool closer(const PredictedFigures& a, const PredictedFigures& b, const Limits& l) {
  const double ra = limit_ratio(a, l), rb = limit_ratio(b, l);
  if (std::abs(ra - rb) > 1e-9 * std::max(ra, rb)) return ra < rb;
  return excess(a, l) < excess(b, l);
}

struct Probe {
  GainDesign design;
  double ratio;
  bool feasible() const { return ratio <= 1; }
  double omega() const { return design.damping.omega_n; }
};

// Every probe is kept; lo/hi index the bracket (-1: not found yet).
class FixedZetaSearch {
 public:
  FixedZetaSearch(double zeta, const DesignScenario& scenario, const Limits& limits, double band,
                  const LimitSearch& search)
      : zeta_(zeta), scenario_(scenario), limits_(limits), band_(band), search_(search) {}

  GainDesign run() {
    // 1. A feasible point.
    const int unit = probe(std::clamp(1.0, search_.omega_min, search_.omega_max));
    const int guess = probe(first_guess(probes_[unit]));
    int lo = -1;
    for (int i : {unit, guess})
      if (probes_[i].feasible() && (lo < 0 || omega(i) > omega(lo))) lo = i;
    if (lo < 0) lo = scan_down(omega(unit) < omega(guess) ? unit : guess);
    // 2. Doubling, then the fine scan from half the first violation.
    for (;;) {
      if (omega(lo) >= search_.omega_max) return probes_[lo].design;  // limits never bind
      const int p = probe(std::min(2 * omega(lo), search_.omega_max));
      if (!probes_[p].feasible()) break;
      lo = p;
    }
    int hi = -1;
    for (double w = omega(lo) * search_.scan_ratio;; w *= search_.scan_ratio) {
      const int p = probe(std::min(w, search_.omega_max));
      if (probes_[p].feasible()) {
        lo = p;
        hi = -1;
        if (omega(p) >= search_.omega_max) return probes_[p].design;
      } else {
        if (hi < 0) hi = p;
        if (omega(p) >= search_.omega_max || omega(p) >= search_.scan_span * omega(lo)) break;
      }
    }
    // 3. The boundary between the largest feasible grid point and the next.
    return refine(lo, hi);
  }

 private:
  double omega(int i) const { return probes_[i].omega(); }

  int probe(double omega) {
    const GainDesign d =
        predict(gains_from_damping(zeta_, omega), scenario_, band_, search_.peaks);
    probes_.push_back({d, limit_ratio(d.predicted, limits_)});
    return static_cast<int>(probes_.size()) - 1;
  }

  // Scaling of the peaks with ω_n at fixed ζ for a start without rate error: rate ∝ ω_n,
  // ε_X and U_X ∝ ω_n² (gyroscopic terms included). A first guess only; the scan corrects it.
  double first_guess(const Probe& unit) const {
    const PredictedFigures& f = unit.design.predicted;
    double scale = kInf;
    auto use = [&](double peak, double bound, double power) {
      if (std::isfinite(bound) && peak > 0) scale = std::min(scale, std::pow(bound / peak, power));
    };
    use(f.peak_rate, limits_.max_rate, 1.0);
    use(f.peak_accel, limits_.max_accel, 0.5);
    use(f.peak_torque, limits_.max_torque, 0.5);
    if (!std::isfinite(scale)) return unit.omega();
    return std::clamp(unit.omega() * scale, search_.omega_min, search_.omega_max);
  }

  // Halve ω_n from the infeasible probe hi until feasible; returns the feasible probe.
  int scan_down(int hi) {
    // Consecutive halvings that improved neither the worst ratio nor the total excess by 0.1 %.
    int flat = 0;
    for (;;) {
      if (omega(hi) <= search_.omega_min || flat >= 2) unattainable();
      const int p = probe(std::max(0.5 * omega(hi), search_.omega_min));
      if (probes_[p].feasible()) return p;
      const PredictedFigures &now = probes_[p].design.predicted, &before = probes_[hi].design.predicted;
      const bool improved = probes_[p].ratio < (1 - 1e-3) * probes_[hi].ratio ||
                            excess(now, limits_) < (1 - 1e-3) * excess(before, limits_);
      flat = improved ? 0 : flat + 1;
      hi = p;
    }
  }

  [[noreturn]] void unattainable() const {
    const auto closest = std::min_element(
        probes_.begin(), probes_.end(), [this](const Probe& a, const Probe& b) {
          return closer(a.design.predicted, b.design.predicted, limits_);
        });
    const GainDesign& c = closest->design;
    throw UnattainableSpecification(
        "limits unattainable at zeta = " + fixed(zeta_) + " for omega_n in [" +
            fixed(search_.omega_min) + ", " + fixed(search_.omega_max) +
            "] rad/s (lower gains no longer help); the closest attainable figures are " +
            describe(c) + "; " + limit_text(c.predicted, limits_),
        c);
  }

  GainDesign refine(int lo, int hi) {
    const double ga = probes_[lo].ratio - 1, gb = probes_[hi].ratio - 1;
    if (ga < 0) {
      std::uintmax_t iterations = 100;
      const double tol = search_.log_tolerance;
      boost::math::tools::toms748_solve([&](double x) { return probes_[probe(std::exp(x))].ratio - 1; },
                                        std::log(omega(lo)), std::log(omega(hi)), ga, gb,
                                        [tol](double u, double v) { return std::abs(v - u) <= tol; },
                                        iterations);
    }
    // The largest feasible ω_n seen (the bracket's feasible end).
    int best = lo;
    for (int i = 0; i < static_cast<int>(probes_.size()); ++i)
      if (probes_[i].feasible() && omega(i) > omega(best) && omega(i) < omega(hi)) best = i;
    return probes_[best].design;
  }

  double zeta_;
  const DesignScenario& scenario_;
  const Limits& limits_;
  double band_;
  const LimitSearch& search_;
  std::vector<Probe> probes_;
};

void require_search(const LimitSearch& s) {
  require_finite(s.zeta_min, "zeta_min");
  require_finite(s.zeta_max, "zeta_max");
  gains_from_damping(s.zeta_min, 1.0);  // ζ ≤ 0: UnstableRequest
  if (s.zeta_max < s.zeta_min)
    throw std::invalid_argument("zeta range is empty: zeta_max " + format_number(s.zeta_max) +
                                " < zeta_min " + format_number(s.zeta_min));
  if (s.zeta_max > s.zeta_min && s.zeta_points < 2)
    throw std::invalid_argument("a zeta range needs zeta_points >= 2, got " +
                                std::to_string(s.zeta_points));
  require_positive(s.omega_min, "omega_min");
  require_positive(s.omega_max, "omega_max");
  if (s.omega_max < s.omega_min)
    throw std::invalid_argument("omega_n range is empty: omega_max " + format_number(s.omega_max) +
                                " < omega_min " + format_number(s.omega_min));
  require_positive(s.log_tolerance, "log_tolerance");
  if (!(s.scan_ratio > 1 && std::isfinite(s.scan_ratio)))
    throw std::invalid_argument("scan_ratio must be finite and > 1, got " +
                                format_number(s.scan_ratio));
  if (!(s.scan_span >= 1 && std::isfinite(s.scan_span)))
    throw std::invalid_argument("scan_span must be finite and >= 1, got " +
                                format_number(s.scan_span));
}

}  // namespace

void require_limits(const Limits& limits, bool need_one) {
  require_bound(limits.max_rate, "max rate");
  require_bound(limits.max_accel, "max accel");
  require_bound(limits.max_torque, "max torque");
  if (need_one && std::isinf(limits.max_rate) && std::isinf(limits.max_accel) &&
      std::isinf(limits.max_torque))
    throw std::invalid_argument(
        "no finite limit given: nothing bounds the gains (give max rate, accel or torque)");
}

GainDesign predict(const ScalarGains& gains, const DesignScenario& scenario, double band,
                   const PeakOptions& options) {
  const TransientPeaks peaks = transient_peaks(gains, scenario, options);
  const PredictedFigures f{settling_time(gains, band), overshoot(gains), peaks.rate.value,
                           peaks.accel.value, peaks.torque.value};
  return {gains, damping_of(gains), band, f, peaks};
}

double limit_ratio(const PredictedFigures& f, const Limits& l) {
  return std::max({f.peak_rate / l.max_rate, f.peak_accel / l.max_accel,
                   f.peak_torque / l.max_torque});
}

const char* binding_limit(const PredictedFigures& f, const Limits& l) {
  const double r = f.peak_rate / l.max_rate, a = f.peak_accel / l.max_accel,
               u = f.peak_torque / l.max_torque;
  if (r >= a && r >= u) return "peak_rate";
  return a >= u ? "peak_accel" : "peak_torque";
}

std::string describe(const GainDesign& d) {
  const PredictedFigures& f = d.predicted;
  return "zeta " + fixed(d.damping.zeta) + ", omega_n " + fixed(d.damping.omega_n) +
         " rad/s: settling (" + fixed(100 * d.band, 3) + " %) " + fixed(f.settling_s) +
         " s, overshoot " + fixed(100 * f.overshoot) + " %, peak rate " + fixed(f.peak_rate) +
         " rad/s, peak accel " + fixed(f.peak_accel) + " rad/s^2, peak torque " +
         fixed(f.peak_torque) + " N m";
}

GainDesign fastest_within_limits(const DesignScenario& scenario, const Limits& limits,
                                 double band, const LimitSearch& search) {
  require_limits(limits, true);
  require_band(band);
  require_search(search);
  if (search.zeta_max == search.zeta_min)
    return FixedZetaSearch(search.zeta_min, scenario, limits, band, search).run();

  // ζ range: grid, then Brent on the settling time around the best grid point.
  std::optional<GainDesign> best;
  std::optional<UnattainableSpecification> least_bad;
  auto settling_at = [&](double zeta) {
    try {
      const GainDesign d = FixedZetaSearch(zeta, scenario, limits, band, search).run();
      if (!best || d.predicted.settling_s < best->predicted.settling_s) best = d;
      return d.predicted.settling_s;
    } catch (const UnattainableSpecification& e) {
      if (!least_bad ||
          closer(e.closest().predicted, least_bad->closest().predicted, limits))
        least_bad = e;
      return kInf;
    }
  };
  const int n = search.zeta_points;
  const double step = (search.zeta_max - search.zeta_min) / (n - 1);
  int best_index = -1;
  double best_settling = kInf;
  for (int i = 0; i < n; ++i) {
    const double ts = settling_at(search.zeta_min + i * step);
    if (ts < best_settling) best_settling = ts, best_index = i;
  }
  if (!best) throw *least_bad;
  std::uintmax_t iterations = 12;
  boost::math::tools::brent_find_minima(
      settling_at, search.zeta_min + std::max(best_index - 1, 0) * step,
      search.zeta_min + std::min(best_index + 1, n - 1) * step, 20, iterations);
  return *best;
}

void require_within_limits(const GainDesign& design, const DesignScenario& scenario,
                           const Limits& limits, const LimitSearch& search) {
  require_limits(limits, false);
  if (limit_ratio(design.predicted, limits) <= 1) return;
  LimitSearch fixed_zeta = search;
  fixed_zeta.zeta_min = fixed_zeta.zeta_max = design.damping.zeta;
  const std::string requested = "the requested design (" + describe(design) +
                                ") violates the limits: " + limit_text(design.predicted, limits);
  const GainDesign fastest = [&] {
    try {
      return fastest_within_limits(scenario, limits, design.band, fixed_zeta);
    } catch (const UnattainableSpecification& e) {
      throw UnattainableSpecification(requested + "; " + e.what(), e.closest());
    }
  }();
  throw UnattainableSpecification(requested +
                                      "; the closest attainable design at the same zeta settles in " +
                                      fixed(fastest.predicted.settling_s) + " s: " +
                                      describe(fastest),
                                  fastest);
}

}  // namespace etalon
