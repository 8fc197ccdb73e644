#include "etalon/runtime/flight/tracking_program.hpp"

#include "etalon/runtime/flight/hermite_interpolation.hpp"
#include "etalon/runtime/flight/quaternion.hpp"
#include "etalon/runtime/flight/require.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace etalon {

namespace {

struct Hermite {  // ω_Z° on a segment and its exact derivative ε_Z°
  Eigen::Vector3d omega, eps;
};

Hermite hermite(const StreamSample& a, const StreamSample& b, double t) {
  const HermiteValue<Eigen::Vector3d> w =
      cubic_hermite<Eigen::Vector3d>(a.t, a.omega_z, a.eps_z, b.t, b.omega_z, b.eps_z, t);
  return {w.x, w.x_dot};
}

Eigen::Vector4d kinematics(const Eigen::Vector4d& q, const Eigen::Vector3d& w) {
  return 0.5 * to_vector4(from_vector4(q) * pure(w));  // (4.1): λ̇° = ½ λ°∘ω_Z°
}

// λ° from λ°_k at a.t to t by RK4 on substeps bounded in time and in rotation angle.
Eigen::Quaterniond integrate(const StreamSample& a, const StreamSample& b, double t) {
  const double span = t - a.t;
  if (span <= 0) return a.lambda;
  const double rate = std::max({a.omega_z.norm(), b.omega_z.norm(), 1e-300});
  const double bound = std::min(TrackingProgram::max_substep,
                                TrackingProgram::max_substep_angle / rate);
  const int n = std::max(1, static_cast<int>(std::ceil(span / bound)));
  const double h = span / n;
  Eigen::Vector4d q = to_vector4(a.lambda);
  for (int i = 0; i < n; ++i) {
    const double t0 = a.t + i * h;
    const Eigen::Vector3d w0 = hermite(a, b, t0).omega;
    const Eigen::Vector3d wm = hermite(a, b, t0 + h / 2).omega;
    const Eigen::Vector3d w1 = hermite(a, b, t0 + h).omega;
    const Eigen::Vector4d k1 = kinematics(q, w0);
    const Eigen::Vector4d k2 = kinematics(q + h / 2 * k1, wm);
    const Eigen::Vector4d k3 = kinematics(q + h / 2 * k2, wm);
    const Eigen::Vector4d k4 = kinematics(q + h * k3, w1);
    q += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return from_vector4(q.normalized());
}

// Rotation angle between two unit quaternions (as attitudes: the sign does not matter).
double angle_between(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  const Eigen::Quaterniond d = a.conjugate() * b;
  return 2 * std::atan2(d.vec().norm(), std::abs(d.w()));
}

std::string where(std::size_t k, double t) {
  return "sample " + std::to_string(k) + " (t = " + format_number(t) + ")";
}

}  // namespace

TrackingProgram::TrackingProgram(std::vector<StreamSample> samples, double tolerance)
    : samples_(std::move(samples)), tolerance_(require_positive(tolerance, "stream tolerance")) {
  if (samples_.size() < 2)
    throw std::invalid_argument("a tracking stream needs at least 2 samples, got " +
                                std::to_string(samples_.size()));
  for (std::size_t k = 0; k < samples_.size(); ++k) {
    StreamSample& s = samples_[k];
    const std::string name = where(k, s.t);
    require_finite(s.t, (name + " t").c_str());
    require_unit(s.lambda, (name + " lambda").c_str());
    require_finite(s.omega_z, (name + " omega").c_str());
    require_finite(s.eps_z, (name + " eps").c_str());
    s.lambda.normalize();
    if (k == 0) continue;
    const StreamSample& prev = samples_[k - 1];
    if (!(s.t > prev.t))
      throw std::invalid_argument(name + ": times must increase strictly, got t = " +
                                  format_number(s.t) + " after " + format_number(prev.t));
    const Eigen::Quaterniond reached = integrate(prev, s, s.t);
    if (reached.dot(s.lambda) < 0) s.lambda.coeffs() *= -1;  // same attitude, continuous sign
    const double gap = angle_between(reached, s.lambda);
    if (!(gap <= tolerance_))
      throw std::invalid_argument(
          name + ": the integral of the interpolated omega from sample " + std::to_string(k - 1) +
          " reaches lambda within " + format_number(gap) + " rad, above the tolerance " +
          format_number(tolerance_) + " rad (the samples contradict (4.1))");
    worst_gap_ = std::max(worst_gap_, gap);
  }
}

ProgramSample TrackingProgram::on_segment(std::size_t k, double t) const {
  const StreamSample& a = samples_[k];
  const StreamSample& b = samples_[k + 1];
  const Hermite w = hermite(a, b, t);
  return {integrate(a, b, t), w.omega, w.eps};
}

ProgramSample TrackingProgram::at(double t) const {
  require_finite(t, "t");
  // A time past the ends by rounding only (k·dt grids, integrator stages) is the last segment's
  // polynomial, continued; anything farther is refused.
  const double slack = 1e-9 * (1 + std::max(std::abs(start_time()), std::abs(end_time())));
  if (!(t >= start_time() - slack && t <= end_time() + slack))
    throw OutsideStreamSpan("tracking stream: t = " + format_number(t) +
                                " is outside the stream's span [" + format_number(start_time()) +
                                ", " + format_number(end_time()) + "]");
  // The segment [t_k, t_k+1) holding t; the last sample closes the last segment.
  const auto it = std::upper_bound(samples_.begin(), samples_.end(), t,
                                   [](double x, const StreamSample& s) { return x < s.t; });
  std::size_t k = static_cast<std::size_t>(it - samples_.begin());
  k = k == 0 ? 0 : k - 1;
  if (k + 1 >= samples_.size()) k = samples_.size() - 2;  // t = t_last (or past it by rounding)
  if (t == samples_[k + 1].t) {
    const StreamSample& b = samples_[k + 1];  // the sample itself at its own time
    return {b.lambda, b.omega_z, b.eps_z};
  }
  return on_segment(k, t);
}

std::vector<StreamSample> read_stream_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("stream file '" + path + "' cannot be read");
  static const char* const columns[] = {"t", "q0", "q1", "q2", "q3", "w1", "w2", "w3", "e1", "e2", "e3"};
  std::vector<StreamSample> out;
  std::string line;
  int line_no = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> fields;
    std::stringstream ss(line);
    for (std::string f; std::getline(ss, f, ',');) fields.push_back(f);
    const std::string at = "stream file '" + path + "' line " + std::to_string(line_no);
    if (!header) {
      std::string expected;
      for (const char* c : columns) expected += (expected.empty() ? "" : ",") + std::string(c);
      if (line != expected)
        throw std::invalid_argument(at + ": header must be '" + expected + "', got '" + line + "'");
      header = true;
      continue;
    }
    if (fields.size() != 11)
      throw std::invalid_argument(at + ": expected 11 fields, got " + std::to_string(fields.size()));
    double v[11];
    for (int i = 0; i < 11; ++i) {
      const char* s = fields[i].c_str();
      char* end = nullptr;
      v[i] = std::strtod(s, &end);
      while (end && (*end == ' ' || *end == '\t')) ++end;
      if (end == s || *end != '\0' || !std::isfinite(v[i]))
        throw std::invalid_argument(at + ": column " + columns[i] + " must be a finite number, got '" +
                                    fields[i] + "'");
    }
    out.push_back({v[0], Eigen::Quaterniond(v[1], v[2], v[3], v[4]), {v[5], v[6], v[7]}, {v[8], v[9], v[10]}});
  }
  if (!header) throw std::invalid_argument("stream file '" + path + "' has no header line");
  return out;
}

}  // namespace etalon
