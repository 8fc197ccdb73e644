#pragma once
// What a Monte Carlo campaign disperses, and the draws of one run. Every parameter draws from its
// own RandomStream keyed by (master seed, parameter name, run index) (random_stream.hpp); the
// stream names are the `stream` strings below, which the dry run prints beside the values. Each of
// these is one registered dispersion, runtime/campaign/dispersions/<key>.cpp (dispersion.hpp), which
// parses, draws and applies it; another dispersion keeps its configuration in Dispersions::more.
#include "etalon/generated/law_interface.hpp"
#include "etalon/runtime/flight/inertia_tensor.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <any>
#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace etalon {

// A closed interval [lo, hi], lo ≤ hi (lo = hi: the value itself).
struct Interval {
  double lo = 0;
  double hi = 0;
};

// The initial attitude error ν*(0) = λ̄°(0)∘λ(0). so3: uniform on SO(3) (Haar; both quaternion
// signs, the loops then take λ(0) on λ°(0)'s hemisphere); angle: φ uniform in angle_deg about an
// axis uniform on the sphere. Stream "attitude".
struct AttitudeDispersion {
  enum class Kind { so3, angle };
  Kind kind = Kind::so3;
  Interval angle_deg;
};

// The initial rate error Δω_X(0) = ω_X(0) − ν̄*∘ω_Z°(0)∘ν* (body axes: the body's rate relative to
// the program's, the same body state whatever the law): magnitude uniform in [lo, hi] rad/s,
// direction uniform. Stream "rate".
struct RateDispersion {
  Interval magnitude;
};

// The body: principal moments I_i (1 + δ_i), δ_i uniform in `relative` or normal with standard
// deviation `sigma`, redrawn (whole triples, up to max_draws times) until the moments are positive
// and satisfy the triangle inequalities of a physical body; principal axes kept, or uniform on
// SO(3). The law is given the same tensor as the plant. Stream "inertia".
struct InertiaDispersion {
  enum class Distribution { uniform, normal };
  static constexpr int max_draws = 1000;
  Distribution distribution = Distribution::uniform;
  Interval relative;
  double sigma = 0;
  bool rotate_axes = false;
};

// Gains: a scalar-gain law's p0, q0 uniform in their intervals (streams "gains.p0", "gains.q0");
// every gain component of any structure scaled by (1 + U(−relative, relative)) (stream
// "gains.relative", one factor per packed component). A run whose gains leave the law's reference
// form unstable is refused, never flown.
struct GainDispersion {
  std::optional<Interval> p0;
  std::optional<Interval> q0;
  double relative = 0;
};

// A named parameter of the campaign's program model (campaign.hpp), uniform in its interval;
// stream "program.<name>".
struct ProgramDispersion {
  std::string name;
  Interval range;
};

// The gyro's constant bias per run (the sampled controller; gyro_sensor.hpp gives the rest of the
// gyro's errors): magnitude uniform in [lo, hi] rad/s, direction uniform. Stream "gyro.bias".
struct GyroBiasDispersion {
  Interval magnitude;
};

struct Dispersions {
  std::optional<AttitudeDispersion> attitude;
  std::optional<RateDispersion> rate;
  std::optional<InertiaDispersion> inertia;
  std::optional<GainDispersion> gains;
  std::vector<ProgramDispersion> program;
  std::optional<GyroBiasDispersion> gyro_bias;
  // The configurations of the other registered dispersions (dispersion.hpp), by key.
  std::map<std::string, std::any> more;
};

// The drawn inputs of one run; the nominal value where nothing is dispersed.
struct RunDraw {
  std::uint64_t run = 0;
  Eigen::Quaterniond attitude_error = Eigen::Quaterniond::Identity();  // ν*(0)
  Eigen::Vector3d rate_error = Eigen::Vector3d::Zero();                 // Δω_X(0), rad/s
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Identity();                // J, kg m²
  std::optional<double> p0, q0;                                         // scalar-gain laws
  std::array<double, generated::max_gains> gain_factors{};              // 1 + δ per packed component
  std::vector<std::pair<std::string, double>> program;                  // the program model's parameters
  Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero();                  // rad/s, added to the gyro's own
  std::map<std::string, std::vector<double>> more;                      // the other dispersions' draws, by key
};

// The nominal start and body a campaign disperses around.
struct NominalRun {
  Eigen::Quaterniond attitude_error = Eigen::Quaterniond::Identity();
  Eigen::Vector3d rate_error = Eigen::Vector3d::Zero();
  InertiaTensor inertia{Eigen::Matrix3d::Identity()};
};

// Run `run`'s draws: every registered dispersion's (dispersion.hpp), in the registry's order.
// InertiaDispersion that finds no physical body in max_draws triples throws
// std::invalid_argument naming the run (the run is then refused).
RunDraw draw_run(std::uint64_t seed, std::uint64_t run, const Dispersions& dispersions,
                 const NominalRun& nominal);

}  // namespace etalon
