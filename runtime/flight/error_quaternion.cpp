#include "runtime/flight/error_quaternion.hpp"

#include "runtime/flight/quaternion.hpp"
#include "runtime/flight/require.hpp"

#include <stdexcept>
#include <string>

namespace etalon {

Eigen::Vector4d error_quaternion(Algorithm algorithm, const Eigen::Quaterniond& lambda,
                                 const Eigen::Quaterniond& lambda_p, double s) {
  require_unit(lambda, "lambda");
  require_unit(lambda_p, "program lambda");
  require_positive(s, "s");
  switch (algorithm) {
    case Algorithm::delta_5_1_5_6: return to_vector4(lambda * lambda_p.conjugate()) / s;
    case Algorithm::Delta_5_7_5_12: return to_vector4(lambda_p.conjugate() * lambda) / s;
  }
  throw std::invalid_argument("unknown algorithm " + std::to_string(static_cast<int>(algorithm)));
}

}  // namespace etalon
