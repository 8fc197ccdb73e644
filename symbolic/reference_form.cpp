#include "symbolic/reference_form.hpp"

namespace etalon::symbolic {

Quat ReferenceForm::unit_error(const ControlledBody& b) const {
  return kind_ == Kind::form_1_3 ? b.lambda * conj(b.lambda_p) : conj(b.lambda_p) * b.lambda;
}

Quat ReferenceForm::residual(const Quat& N, const Quat& Nd, const Quat& Ndd, const Quat& p,
                             const Quat& q) const {
  const Quat mu = N - Quat::from_scalar(1);
  if (kind_ == Kind::form_1_3) return Ndd + p * Nd + q * mu;   // (1.3)
  return Ndd + Nd * p + mu * q;                                // (1.4)
}

}  // namespace etalon::symbolic
