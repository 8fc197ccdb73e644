#include "etalon/runtime/campaign/dispersions.hpp"

#include "etalon/runtime/campaign/random_stream.hpp"
#include "etalon/runtime/flight/quaternion.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <stdexcept>
#include <string>

namespace etalon {

namespace {

constexpr double kPi = 3.14159265358979323846;

bool physical(const Eigen::Vector3d& I) {
  return I.minCoeff() > 0 && I[0] <= I[1] + I[2] && I[1] <= I[0] + I[2] && I[2] <= I[0] + I[1];
}

Eigen::Matrix3d dispersed_inertia(RandomStream& stream, const InertiaDispersion& d,
                                  const InertiaTensor& nominal, std::uint64_t run) {
  const Eigen::Vector3d I0 = nominal.principal_moments();
  // The nominal principal axes, the eigenvectors in the order of principal_moments() (ascending).
  const Eigen::Matrix3d nominal_axes =
      d.rotate_axes ? Eigen::Matrix3d::Identity()
                    : Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(nominal.matrix()).eigenvectors();
  for (int attempt = 0; attempt < InertiaDispersion::max_draws; ++attempt) {
    Eigen::Vector3d I;
    for (int i = 0; i < 3; ++i)
      I[i] = I0[i] * (1 + (d.distribution == InertiaDispersion::Distribution::uniform
                               ? stream.uniform(d.relative.lo, d.relative.hi)
                               : d.sigma * stream.normal()));
    if (!physical(I)) continue;
    const Eigen::Matrix3d axes = d.rotate_axes ? stream.rotation().toRotationMatrix() : nominal_axes;
    const Eigen::Matrix3d J = axes * I.asDiagonal() * axes.transpose();
    return 0.5 * (J + J.transpose());  // symmetric to the last bit
  }
  throw std::invalid_argument("run " + std::to_string(run) + ": the inertia dispersion drew no physical body (positive moments within the triangle inequalities) in " +
                              std::to_string(InertiaDispersion::max_draws) + " attempts");
}

}  // namespace

RunDraw draw_run(std::uint64_t seed, std::uint64_t run, const Dispersions& dispersions,
                 const NominalRun& nominal) {
  RunDraw d;
  d.run = run;
  d.attitude_error = nominal.attitude_error;
  d.rate_error = nominal.rate_error;
  d.inertia = nominal.inertia.matrix();
  d.gain_factors.fill(1.0);
  if (const auto& a = dispersions.attitude) {
    RandomStream s(seed, "attitude", run);
    if (a->kind == AttitudeDispersion::Kind::so3) {
      d.attitude_error = s.rotation();
    } else {
      const double phi = s.uniform(a->angle_deg.lo, a->angle_deg.hi) * kPi / 180;
      const Eigen::Vector3d e = s.unit_vector();
      d.attitude_error = make_quaternion(std::cos(phi / 2), std::sin(phi / 2) * e);
    }
  }
  if (const auto& r = dispersions.rate) {
    RandomStream s(seed, "rate", run);
    const double m = s.uniform(r->magnitude.lo, r->magnitude.hi);
    d.rate_error = m * s.unit_vector();
  }
  if (const auto& i = dispersions.inertia) {
    RandomStream s(seed, "inertia", run);
    d.inertia = dispersed_inertia(s, *i, nominal.inertia, run);
  }
  if (const auto& g = dispersions.gains) {
    if (g->p0) d.p0 = RandomStream(seed, "gains.p0", run).uniform(g->p0->lo, g->p0->hi);
    if (g->q0) d.q0 = RandomStream(seed, "gains.q0", run).uniform(g->q0->lo, g->q0->hi);
    if (g->relative > 0) {
      RandomStream s(seed, "gains.relative", run);
      for (double& f : d.gain_factors) f = 1 + s.uniform(-g->relative, g->relative);
    }
  }
  for (const ProgramDispersion& p : dispersions.program)
    d.program.emplace_back(p.name, RandomStream(seed, "program." + p.name, run).uniform(p.range.lo, p.range.hi));
  if (const auto& g = dispersions.gyro_bias) {
    RandomStream s(seed, "gyro.bias", run);
    const double m = s.uniform(g->magnitude.lo, g->magnitude.hi);
    d.gyro_bias = m * s.unit_vector();
  }
  return d;
}

}  // namespace etalon
