#include "etalon/runtime/campaign/random_stream.hpp"

#include <boost/random/normal_distribution.hpp>
#include <boost/random/uniform_on_sphere.hpp>
#include <boost/random/uniform_real_distribution.hpp>

#include <random>
#include <vector>

namespace etalon {

namespace {

// The 32-bit words of the key: the seed's two halves, the name's bytes, the run's two halves.
std::seed_seq key_sequence(std::uint64_t seed, std::string_view parameter, std::uint64_t run) {
  std::vector<std::uint32_t> words;
  words.reserve(parameter.size() + 5);
  words.push_back(static_cast<std::uint32_t>(seed));
  words.push_back(static_cast<std::uint32_t>(seed >> 32));
  for (char c : parameter) words.push_back(static_cast<unsigned char>(c));
  words.push_back(0xffffffffu);  // ends the name: ("ab", run) and ("a", …) never share a key
  words.push_back(static_cast<std::uint32_t>(run));
  words.push_back(static_cast<std::uint32_t>(run >> 32));
  return std::seed_seq(words.begin(), words.end());
}

}  // namespace

RandomStream::RandomStream(std::uint64_t master_seed, std::string_view parameter, std::uint64_t run) {
  std::seed_seq key = key_sequence(master_seed, parameter, run);
  engine_.seed(key);
}

double RandomStream::uniform(double lo, double hi) {
  // A degenerate interval is its one value: Boost's distribution draws until x < hi, which never
  // happens for lo == hi. One word is still taken, so the stream advances as for any interval.
  if (!(lo < hi)) {
    engine_();
    return lo;
  }
  return boost::random::uniform_real_distribution<double>(lo, hi)(engine_);
}

double RandomStream::normal() { return boost::random::normal_distribution<double>()(engine_); }

Eigen::Vector3d RandomStream::unit_vector() {
  const std::vector<double> v = boost::random::uniform_on_sphere<double>(3)(engine_);
  return {v[0], v[1], v[2]};
}

Eigen::Quaterniond RandomStream::rotation() {
  const std::vector<double> v = boost::random::uniform_on_sphere<double>(4)(engine_);
  return Eigen::Quaterniond(v[0], v[1], v[2], v[3]).normalized();
}

}  // namespace etalon
