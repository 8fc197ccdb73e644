#pragma once
// Tracking of, or docking with, a moving object (sec. 4): a stream of the object's samples
// (t_k, λ°_k, ω°_k, ε°_k), ω° and ε° in the object's (Z) axes, interpolated so that (4.1) holds.
//
// Interpolation. On [t_k, t_k+1] ω_Z°(t) is the cubic Hermite interpolant of (ω°_k, ε°_k) and
// (ω°_k+1, ε°_k+1), and ε_Z°(t) is its exact derivative, so dω_Z°/dt = ε_Z° holds exactly. λ°(t) is
// the solution of 2 λ̇° = λ°∘ω_Z° from λ°_k at t_k (classical Runge-Kutta on substeps of at most
// max_substep seconds and of at most max_substep_angle radians of rotation, then normalized; against
// Odeint at 1e-14 its error is 4e-12 rad on a 0.25 s stream of a 0.14 rad/s tumble,
// tests/test_runtime_program_motions.cpp). So λ° is the integral of the interpolated ω° on every
// segment, to that accuracy.
//
// Consistency. The stream is accepted only if, on every segment, that integral reaches the
// stream's own λ°_k+1 within `tolerance` (the rotation angle between the two, radians): a larger
// gap means the samples contradict each other (wrong rate, a skipped sample, a sign flip) and the
// constructor refuses the stream naming the sample. At t_k+1 the program restarts from λ°_k+1, so
// λ° jumps by at most `tolerance` at a sample.
#include "etalon/runtime/flight/program_motion.hpp"

#include <stdexcept>
#include <string>
#include <vector>

namespace etalon {

struct StreamSample {
  double t;
  Eigen::Quaterniond lambda;  // λ°, unit (the sign is free: each sample is taken into the hemisphere of its predecessor)
  Eigen::Vector3d omega_z;    // ω_Z°
  Eigen::Vector3d eps_z;      // ε_Z°
};

// A time outside the stream's span, asked of TrackingProgram::at: still the caller's mistake
// (std::invalid_argument), typed so that a caller who sampled the program itself (a design's
// transient horizon) can tell it from a refusal of its own values.
class OutsideStreamSpan : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

class TrackingProgram final : public ProgramMotion {
 public:
  static constexpr double default_tolerance = 1e-9;  // rad
  static constexpr double max_substep = 0.01;         // s
  static constexpr double max_substep_angle = 2e-3;   // rad

  // At least two samples, strictly increasing finite t, unit λ°, finite ω°, ε°, tolerance > 0 and
  // finite, and consistent as above; std::invalid_argument naming the sample and the value
  // ("sample 12 (t = 1.2): the integral of the interpolated omega reaches lambda within 3.1e-06 rad,
  // above the tolerance 1e-09 rad") otherwise.
  explicit TrackingProgram(std::vector<StreamSample> samples, double tolerance = default_tolerance);
  // t in [first t, last t] (up to a rounding slack of 1e-9 (1 + |t_end|), where the end segment's
  // polynomial continues); std::invalid_argument naming t and the stream's span otherwise.
  ProgramSample at(double t) const override;

  double start_time() const noexcept { return samples_.front().t; }
  double end_time() const noexcept { return samples_.back().t; }
  double tolerance() const noexcept { return tolerance_; }
  // The largest gap found between the integral and the next sample (rad), ≤ tolerance().
  double worst_gap() const noexcept { return worst_gap_; }

 private:
  ProgramSample on_segment(std::size_t k, double t) const;
  std::vector<StreamSample> samples_;
  double tolerance_;
  double worst_gap_ = 0;
};

// A stream from a CSV file with the header line t,q0,q1,q2,q3,w1,w2,w3,e1,e2,e3 (λ° scalar first,
// ω_Z°, ε_Z°), one sample per line; blank lines and lines starting with '#' are skipped.
// std::invalid_argument naming the file, the line and the column for a missing file, a wrong header,
// a wrong field count or a field that is not a finite number.
std::vector<StreamSample> read_stream_csv(const std::string& path);

}  // namespace etalon
