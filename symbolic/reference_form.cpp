#include "symbolic/reference_form.hpp"

namespace etalon::symbolic {

Quat ReferenceForm::unit_error(const ControlledBody& b) const {
  return kind_ == Kind::form_1_3 ? b.lambda * conj(b.lambda_p) : conj(b.lambda_p) * b.lambda;
}

Vec3 ReferenceForm::program_acceleration(const ControlledBody& b) const {
  if (kind_ == Kind::form_1_3) return b.eps_z;                                       // (2.7)
  const Quat nu = unit_error(b);
  return (conj(nu) * Quat::from_vector(b.eps_z) * nu).v;                             // (2.8)
}

Quat ReferenceForm::residual(const Quat& N, const Quat& Nd, const Quat& Ndd, const Quat& p,
                             const Quat& q) const {
  const Quat mu = N - Quat::from_scalar(1);
  if (kind_ == Kind::form_1_3) return Ndd + p * Nd + q * mu;   // (1.3)
  return Ndd + Nd * p + mu * q;                                // (1.4)
}

}  // namespace etalon::symbolic
