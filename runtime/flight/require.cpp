#include "etalon/runtime/flight/require.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace etalon {

std::string format_number(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, res.ptr);
}

std::string format_vector(const Eigen::VectorXd& v) {
  std::string out = "(";
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    if (i > 0) out += ", ";
    out += format_number(v[i]);
  }
  return out + ")";
}

double require_finite(double x, const char* name) {
  if (!std::isfinite(x))
    throw std::invalid_argument(std::string(name) + " must be finite, got " + format_number(x));
  return x;
}

double require_positive(double x, const char* name) {
  if (!std::isfinite(x) || !(x > 0))
    throw std::invalid_argument(std::string(name) + " must be finite and > 0, got " +
                                format_number(x));
  return x;
}

void refuse_non_finite(const Eigen::VectorXd& v, const char* name) {
  throw std::invalid_argument(std::string(name) + " must be finite, got " + format_vector(v));
}

}  // namespace etalon
