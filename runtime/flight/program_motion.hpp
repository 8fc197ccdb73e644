#pragma once
// Program (desired) angular motion, sec. 4: λ°(t), ω_Z°(t), ε_Z°(t) tied by (4.1)
// 2 λ̇° = λ°∘ω_Z°, ω̇_Z° = ε_Z°.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace etalon {

struct ProgramSample {
  Eigen::Quaterniond lambda;  // λ°: attitude of Z in ξ, unit
  Eigen::Vector3d omega_z;    // ω_Z°: absolute rate of Z, in Z axes
  Eigen::Vector3d eps_z;      // ε_Z° = dω_Z°/dt, in Z axes
};

class ProgramMotion {
 public:
  virtual ~ProgramMotion() = default;
  virtual ProgramSample at(double t) const = 0;
};

// Rest (sec. 4): λ° constant, ω_Z° = ε_Z° = 0.
class RestProgram final : public ProgramMotion {
 public:
  explicit RestProgram(const Eigen::Quaterniond& lambda);  // unit, else std::invalid_argument
  ProgramSample at(double t) const override;

 private:
  Eigen::Quaterniond lambda_;
};

}  // namespace etalon
