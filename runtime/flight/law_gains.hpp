#pragma once
// The gains of a law, of any structure the catalogue has (generated/law_interface.hpp): scalar
// p0, q0; matrix P0 = diag(p0) + K(p_v), Q0 = diag(q0) + K(q_v); quaternion p, q. A value type
// that holds them packed in the generated structs' order, ready for the uniform kernel signature.
#include "etalon/generated/law_interface.hpp"
#include "etalon/runtime/flight/scalar_gains.hpp"

#include <Eigen/Core>

#include <array>
#include <string>

namespace etalon {

using generated::GainStructure;

const char* to_string(GainStructure structure);   // "scalar", "matrix", "quaternion"

class LawGains {
 public:
  // Scalar gains (implicit: every scalar law takes ScalarGains as they are).
  LawGains(const ScalarGains& gains);  // NOLINT(google-explicit-constructor)
  // Diagonal entries finite and > 0, skew vectors finite; std::invalid_argument naming the value.
  static LawGains matrix(const Eigen::Vector3d& p0, const Eigen::Vector3d& p_v,
                         const Eigen::Vector3d& q0, const Eigen::Vector3d& q_v);
  // p, q scalar first, finite, p0 > 0 and q0 > 0 (necessary, sec. 3.2), and asymptotically stable
  // for (1.3) and (1.4) alike (require_stable_quaternion_gains, reference_form.hpp: an 8×8 eigen
  // decomposition, here once rather than per evaluation); std::invalid_argument naming the value.
  static LawGains quaternion(const Eigen::Vector4d& p, const Eigen::Vector4d& q);

  GainStructure structure() const noexcept { return structure_; }
  const double* packed() const noexcept { return packed_.data(); }
  int size() const noexcept { return size_; }
  // The scalar gains; std::invalid_argument unless structure() is scalar.
  ScalarGains scalar() const;
  // "scalar gains p0 = 1, q0 = 0.25" and the like, for messages.
  std::string describe() const;

 private:
  LawGains(GainStructure structure, int size) : structure_(structure), size_(size) {}
  GainStructure structure_;
  int size_;
  std::array<double, generated::max_gains> packed_{};
};

}  // namespace etalon
