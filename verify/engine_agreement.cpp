#include "verify/engine_agreement.hpp"

#include "etalon/runtime/flight/require.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace etalon {

EngineAgreement compare_engines(const CrosscheckResult& a, const CrosscheckResult& b) {
  if (a.law != b.law || a.regime != b.regime || a.tolerance != b.tolerance)
    throw std::invalid_argument("compare_engines: " + a.law + " " + a.regime + " and " + b.law + " " + b.regime +
                                " are not one case");
  if (a.rows.size() != b.rows.size())
    throw std::invalid_argument("compare_engines: " + a.law + " " + a.regime + ": " + std::to_string(a.rows.size()) +
                                " rows on " + a.engine + ", " + std::to_string(b.rows.size()) + " on " + b.engine);
  EngineAgreement r;
  r.first = a.engine;
  r.second = b.engine;
  r.tolerance = std::min(a.tolerance, kEngineAgreementTolerance);
  r.mu_difference_bound = a.max_mu_error + b.max_mu_error;
  for (std::size_t i = 0; i < a.rows.size(); ++i) {
    const CrosscheckRow &x = a.rows[i], &y = b.rows[i];
    if (std::abs(x.t - y.t) > 1e-12 * std::max(1.0, std::abs(x.t)))
      throw std::invalid_argument("compare_engines: row " + std::to_string(i) + " at t = " + format_number(x.t) +
                                  " on " + a.engine + ", " + format_number(y.t) + " on " + b.engine);
    const double mu = (x.mu - y.mu).norm();
    if (!(mu <= r.max_mu_difference)) {  // NaN too
      r.max_mu_difference = std::isnan(mu) ? INFINITY : mu;
      r.max_mu_difference_time = x.t;
    }
    const double lambda = (x.q - y.q).norm(), rate = (x.w - y.w).norm();
    r.max_lambda_difference = std::isnan(lambda) ? INFINITY : std::max(r.max_lambda_difference, lambda);
    r.max_rate_difference = std::isnan(rate) ? INFINITY : std::max(r.max_rate_difference, rate);
    ++r.rows;
  }
  return r;
}

}  // namespace etalon
