#pragma once
// The figures of one run of a paper law, from the run's continuous solution (loop_interval.hpp,
// dense_figure.hpp), not from its samples: peaks of |Δω_X| and |U_X|, max |μ − μ_exact| and
// max |φ − φ_predicted| are maxima of the extension located by Brent's method, the settling time
// is the last downward crossing of φ through settle_deg located by TOMS 748 on it, the saturated
// time is the measure of the intervals on a saturated branch (their ends are located switches in the
// continuous loop, control instants in the sampled one). The same for any output interval:
// nothing here sees the output rows. Accuracy (docs/campaign.md): the maxima to the integrator's
// tolerance in the state (a located maximum's value is second order in its time's error), below
// `mu_resolution` / `phi_resolution_deg` (the integrator's noise of an ideal run) the larger end of
// each interval; the crossing to the time's last bits on the extension.
#include "etalon/runtime/design/exact_transient.hpp"
#include "etalon/runtime/flight/law.hpp"
#include "etalon/runtime/flight/program_motion.hpp"
#include "etalon/runtime/simulation/loop_interval.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <functional>

namespace etalon {

class RunFigures {
 public:
  static constexpr double mu_resolution = 1e-9;        // |μ − μ_exact| refined above this
  static constexpr double phi_resolution_deg = 1e-7;  // |φ − φ_predicted| refined above this, degrees

  // A paper law's run against its exact transient (φ_predicted from μ_exact by error_angle_deg).
  RunFigures(const ProgramMotion& program, const LawTransient& exact, ErrorVariable variable, double settle_deg);
  // A baseline's run against its prediction φ_predicted(t) (degrees; the small-angle
  // linearization, small_angle_prediction.hpp): no exact transient, max_mu_error stays 0; the
  // changes of the law's sign (LoopSample::sign) between intervals are counted.
  RunFigures(const ProgramMotion& program, std::function<double(double)> predicted_phi_deg, double settle_deg);

  void operator()(const LoopInterval& interval);

  // The error angle φ (degrees) and |Δω_X| of a sample on this run's program.
  double phi_deg(const LoopSample& s) const;
  double relative_rate(const LoopSample& s) const;

  bool empty() const noexcept { return intervals_ == 0; }
  double settling_time() const noexcept { return settled_ ? settling_time_ : INFINITY; }  // s
  // The same criterion on φ_predicted(t) = error_angle_deg(μ_exact(t)), refined on the transient
  // itself by bisection between the intervals' ends.
  double predicted_settling_time() const noexcept { return predicted_settled_ ? predicted_settling_ : INFINITY; }
  double peak_rate = 0;            // max |Δω_X|, rad/s
  double peak_torque = 0;          // max |U_X|, N m
  double max_mu_error = 0;         // max |μ − μ_exact|
  double max_mu_error_time = 0;    // where
  double max_phi_deviation_deg = 0;  // max |φ − φ_predicted|, degrees
  double saturated_time = 0;       // s on a saturated branch
  double final_phi_deg = 0, final_rate = 0, end_time = 0;  // at the last interval's end
  std::uint64_t sign_switches = 0;  // a baseline's sign changes (0 for the paper's laws)
  std::uint64_t intervals() const noexcept { return intervals_; }

 private:
  const ProgramMotion& program_;
  const LawTransient* exact_ = nullptr;  // null for a baseline
  ErrorVariable variable_{};
  std::function<double(double)> predicted_;  // φ_predicted(t), degrees
  int last_sign_ = 0;
  struct ExactAt {
    double t;
    Eigen::Vector4d mu, mu_dot;
  };
  ExactAt cached_{0, Eigen::Vector4d::Zero(), Eigen::Vector4d::Zero()};  // the last interval's end
  bool cached_known_ = false;
  LoopSample last_end_{};                      // the last interval's end, its figures and their rates
  std::array<double, 5> last_values_{}, last_rates_{};
  double settle_;
  bool settled_ = false;
  double settling_time_ = INFINITY;
  std::uint64_t intervals_ = 0;
  bool predicted_settled_ = false;
  double predicted_settling_ = INFINITY, last_predicted_ = 0;
};

}  // namespace etalon
