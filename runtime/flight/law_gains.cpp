#include "etalon/runtime/flight/law_gains.hpp"

#include "etalon/runtime/flight/reference_form.hpp"
#include "etalon/runtime/flight/require.hpp"

#include <stdexcept>

namespace etalon {

const char* to_string(GainStructure structure) {
  switch (structure) {
    case GainStructure::scalar: return "scalar";
    case GainStructure::matrix: return "matrix";
    case GainStructure::quaternion: return "quaternion";
  }
  return "unknown";
}

LawGains::LawGains(const ScalarGains& gains)
    : structure_(GainStructure::scalar), size_(generated::ScalarGainInputs::size) {
  generated::ScalarGainInputs g{gains.p0(), gains.q0()};
  g.to(packed_.data());
}

LawGains LawGains::matrix(const Eigen::Vector3d& p0, const Eigen::Vector3d& p_v,
                          const Eigen::Vector3d& q0, const Eigen::Vector3d& q_v) {
  for (int i = 0; i < 3; ++i) {
    require_positive(p0[i], "matrix gain P0 diagonal entry");
    require_positive(q0[i], "matrix gain Q0 diagonal entry");
  }
  require_finite(p_v, "matrix gain p_v");
  require_finite(q_v, "matrix gain q_v");
  LawGains out(GainStructure::matrix, generated::MatrixGainInputs::size);
  generated::MatrixGainInputs g{};
  for (int i = 0; i < 3; ++i) g.p0[i] = p0[i], g.p_v[i] = p_v[i], g.q0[i] = q0[i], g.q_v[i] = q_v[i];
  g.to(out.packed_.data());
  return out;
}

LawGains LawGains::quaternion(const Eigen::Vector4d& p, const Eigen::Vector4d& q) {
  require_finite(p, "quaternion gain p");
  require_finite(q, "quaternion gain q");
  require_positive(p[0], "quaternion gain p0");
  require_positive(q[0], "quaternion gain q0");
  require_stable_quaternion_gains(p, q);  // once here: the same for (1.3) and (1.4)
  LawGains out(GainStructure::quaternion, generated::QuaternionGainInputs::size);
  generated::QuaternionGainInputs g{};
  for (int i = 0; i < 4; ++i) g.p[i] = p[i], g.q[i] = q[i];
  g.to(out.packed_.data());
  return out;
}

ScalarGains LawGains::scalar() const {
  if (structure_ != GainStructure::scalar)
    throw std::invalid_argument(std::string("scalar gains asked of ") + describe());
  const auto g = generated::ScalarGainInputs::from(packed_.data());
  return ScalarGains(g.p0, g.q0);
}

std::string LawGains::describe() const {
  std::string s = std::string(to_string(structure_)) + " gains (";
  for (int i = 0; i < size_; ++i) s += (i ? ", " : "") + format_number(packed_[i]);
  return s + ")";
}

}  // namespace etalon
