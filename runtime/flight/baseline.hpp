#pragma once
// A classical attitude law outside the paper's catalogue, a baseline to compare its laws with (never
// proved, never in `etalon verify`), and the registry of them. A baseline is one file,
// runtime/flight/baselines/<id>.cpp, that implements Baseline and ends with ETALON_REGISTER_BASELINE;
// its header comment carries its equations and citation. BaselineLaw (baseline_law.hpp) holds one with
// its state.
//
// Every baseline tracks the program λ°(t) with the body-frame error quaternion ν* = λ̄°∘λ and the rate
// error Δω_X = ω_X − ω_r, ω_r = ν̄*∘ω_Z°∘ν* the program's rate in body axes (the Δ variables of
// (5.7)–(5.12)); ε_r = ν̄*∘ε_Z°∘ν* is the program's acceleration in body axes and
// ω̇_r = ε_r − ω_X × ω_r = ε_r − Δω_X × ω_r the body-frame derivative of ω_r. Its gains come from ζ, ω_n
// of its small-angle linearization (q_v ≈ θ/2, σ ≈ θ/4, Δω_X ≈ θ̇: θ̈ + 2ζω_n θ̇ + ω_n² θ = 0), which
// holds while the angle stays small; at large angles sin(φ/2) (tan(φ/4)) replaces φ/2 (φ/4) and the
// response slows (speeds up).
//
// Its sign is a hybrid loop's branch s = ±1 (hybrid_integration.hpp): s of the quaternion laws, +1/−1
// for σ / its shadow set. Every baseline switches where the error quaternion's scalar part ν0 crosses
// a level, sign_margin(s) ≥ 0 while the branch s holds.
#include "etalon/runtime/flight/inertia_tensor.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace etalon {

// The errors a baseline's torque is formed from, at one state and program sample.
struct BaselineErrors {
  Eigen::Quaterniond nu;        // ν* = λ̄°∘λ
  Eigen::Vector3d omega_x;      // ω_X
  Eigen::Vector3d omega_r;      // ν̄*∘ω_Z°∘ν*
  Eigen::Vector3d delta;        // Δω_X = ω_X − ω_r
  Eigen::Vector3d eps_r;        // ν̄*∘ε_Z°∘ν*
  Eigen::Vector3d omega_r_dot;  // ε_r − Δω_X × ω_r
  Eigen::Vector3d M;            // the external torque the law knows of
};

// The feedback u = position σ-or-q_v + rate Δω_X: k, c (quaternion laws), K, P per unit J or in N m,
// N m s (scalar gains), as each baseline says.
struct BaselineGains {
  double position = 0, rate = 0;
};

// The small-angle linearization θ̈_i + 2ζ_i ω_n,i θ̇_i + ω_n,i² θ_i = 0 on the columns of `axes`
// (orthonormal, body axes), θ_i the error's rotation vector on them.
struct SmallAngleAxes {
  Eigen::Matrix3d axes;
  Eigen::Vector3d zeta, omega_n;
};

class Baseline {
 public:
  virtual ~Baseline() = default;
  // The name after "baseline:", the stem of its file (registered with it).
  const std::string& id() const noexcept { return id_; }
  // Where "every baseline" lists it: by rank, then id.
  int rank() const noexcept { return rank_; }

  virtual std::string description() const = 0;  // one line
  virtual std::string citation() const = 0;      // who published the law, where
  // The gains of the specification ζ, ω_n (finite, > 0, checked by BaselineLaw) on `inertia`.
  virtual BaselineGains gains(double zeta, double omega_n, const InertiaTensor& inertia) const = 0;
  // A memory h ∈ {−1, +1} switched between steps (commit) with a width δ ("hysteresis").
  virtual bool has_hysteresis() const { return false; }
  // The branch the law takes at ν* with memory h: memoryless laws choose it from ν* alone.
  virtual int sign(const Eigen::Quaterniond& nu, int h) const = 0;
  // The memory after an accepted state (a hysteretic switch); h itself for memoryless laws.
  virtual int switched_memory(const Eigen::Quaterniond& /*nu*/, int h, double /*hysteresis*/) const { return h; }
  // ≥ 0 while the branch `sign` holds: s ν0 by default (the switch at ν0 = 0).
  virtual double sign_margin(const Eigen::Quaterniond& nu, int sign, double hysteresis) const;
  // U_X on the branch `sign` (±1): smooth in the state on the branch, continued beyond its surface.
  virtual Eigen::Vector3d torque_on_branch(const BaselineErrors& e, const BaselineGains& gains,
                                           const Eigen::Matrix3d& J, int sign) const = 0;
  // Its linearization on `inertia` for the specification ζ, ω_n; empty (the default): ζ, ω_n on
  // every axis, whatever J and the program.
  virtual std::optional<SmallAngleAxes> linearization(double /*zeta*/, double /*omega_n*/,
                                                      const InertiaTensor& /*inertia*/) const {
    return std::nullopt;
  }

 private:
  friend bool register_baseline(std::unique_ptr<Baseline>, const char*, int, const char*);
  std::string id_;
  int rank_ = 0;
};

// What the J-scaled laws share: the modified Rodrigues parameters of ν* on the branch `sign`,
// σ = q_v/(1 + q0) (+1) or its shadow set −σ/|σ|² = −q_v/(1 − q0) (−1) ...
Eigen::Vector3d mrp_on_branch(const Eigen::Quaterniond& nu, int sign);
// ... the branch the MRP laws take: the shadow set when |σ| > 1 (⇔ ν0 < 0) ...
int mrp_sign(const Eigen::Quaterniond& nu);
// ... and U_X = J (ω̇_r − u) + ω_X × J ω_X − M_X, whose error dynamics are Δω̇_X = −u exactly.
Eigen::Vector3d j_scaled_torque(const BaselineErrors& e, const Eigen::Vector3d& u, const Eigen::Matrix3d& J);

// Every registered baseline, by rank then id. std::logic_error when two share an id or a file is
// not named by its id.
const std::vector<const Baseline*>& baselines();
// By id (the name after "baseline:"); null when none has it.
const Baseline* find_baseline(const std::string& id);
// By id; std::invalid_argument naming the id and the baselines there are otherwise.
const Baseline& baseline(const std::string& id);
// The ids of baselines(), in their order, and ", "-separated for messages.
std::vector<std::string> baseline_ids();
std::string baseline_names();
// The file a baseline was registered from (its __FILE__).
std::string baseline_source_file(const Baseline& b);
bool register_baseline(std::unique_ptr<Baseline> b, const char* id, int rank, const char* source_file);

}  // namespace etalon

// At global scope in runtime/flight/baselines/<id>.cpp, after the class: registers it under `id` (an
// identifier, the file's stem) and `rank`. The build links every file of runtime/flight/baselines/
// by the anchor etalon::baseline_anchor::<id>, which a list made at configure time references
// (runtime/CMakeLists.txt), so a static library keeps the registration.
#define ETALON_REGISTER_BASELINE(BaselineClass, id, rank)                                                   \
  namespace etalon::baseline_anchor {                                                                      \
  void id() {}                                                                                              \
  }                                                                                                         \
  namespace {                                                                                               \
  const bool baseline_registered = ::etalon::register_baseline(std::make_unique<BaselineClass>(), #id, rank, \
                                                               __FILE__);                                   \
  }
