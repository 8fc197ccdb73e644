#pragma once
// The draws of one dispersed parameter in one run of a campaign. Each stream is keyed by
// (master seed, parameter name, run index) alone, so a run is the same run whatever the thread
// or rank that flies it, and adding a parameter (or a law) to a campaign leaves every other
// parameter's draws unchanged. The key goes through std::seed_seq (its mixing is specified by the
// standard) into Boost.Random's 64-bit Mersenne twister; the distributions are Boost.Random's, so
// a draw is the same on every platform with the same Boost.
#include <boost/random/mersenne_twister.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <string_view>

namespace etalon {

class RandomStream {
 public:
  RandomStream(std::uint64_t master_seed, std::string_view parameter, std::uint64_t run);

  double uniform(double lo, double hi);   // uniform on [lo, hi); lo itself when hi <= lo
  double normal();                        // standard normal
  Eigen::Vector3d unit_vector();          // uniform on the unit sphere S²
  // Uniform on SO(3) (the Haar measure) as a unit quaternion, both signs equally likely: four
  // independent normals normalized (uniform on S³, which covers SO(3) twice).
  Eigen::Quaterniond rotation();

 private:
  boost::random::mt19937_64 engine_;
};

}  // namespace etalon
