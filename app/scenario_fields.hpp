#pragma once
// Typed reading of one scenario file's JSON values: every failure is std::invalid_argument
// "scenario file 'PATH': key \"KEY\" must be EXPECTED, got VALUE", KEY the full dotted path of the
// field ("program.eccentricity"). Shared by the design keys (design_scenario.cpp) and the case keys
// (case_scenario.cpp) of the one scenario schema (docs/scenario.md).
#include <nlohmann/json.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <initializer_list>
#include <stdexcept>
#include <string>

namespace etalon::app {

class FileError {
 public:
  explicit FileError(const std::string& path) : path_(path) {}
  const std::string& path() const noexcept { return path_; }
  [[noreturn]] void fail(const std::string& what) const {
    throw std::invalid_argument("scenario file '" + path_ + "': " + what);
  }
  [[noreturn]] void bad_value(const std::string& key, const nlohmann::json& value,
                              const std::string& expected) const {
    fail("key \"" + key + "\" must be " + expected + ", got " + value.dump());
  }

  double number(const std::string& key, const nlohmann::json& value) const {
    if (!value.is_number()) bad_value(key, value, "a number");
    const double x = value.get<double>();
    if (!std::isfinite(x)) bad_value(key, value, "a finite number");
    return x;
  }

  double positive(const std::string& key, const nlohmann::json& value) const {
    const double x = number(key, value);
    if (!(x > 0)) bad_value(key, value, "a number > 0");
    return x;
  }

  template <std::size_t N>
  std::array<double, N> numbers(const std::string& key, const nlohmann::json& value) const {
    const std::string expected = "an array of " + std::to_string(N) + " finite numbers";
    if (!value.is_array() || value.size() != N) bad_value(key, value, expected);
    std::array<double, N> out{};
    for (std::size_t i = 0; i < N; ++i) {
      if (!value[i].is_number() || !std::isfinite(value[i].get<double>()))
        bad_value(key, value, expected);
      out[i] = value[i].get<double>();
    }
    return out;
  }

  Eigen::Vector3d vector(const std::string& key, const nlohmann::json& value) const {
    const auto a = numbers<3>(key, value);
    return {a[0], a[1], a[2]};
  }

  Eigen::Vector4d vector4(const std::string& key, const nlohmann::json& value) const {
    const auto a = numbers<4>(key, value);
    return {a[0], a[1], a[2], a[3]};
  }

  // A unit quaternion, scalar first (|q| within 1e-9 of 1; normalized).
  Eigen::Quaterniond attitude(const std::string& key, const nlohmann::json& value) const;

  std::string text(const std::string& key, const nlohmann::json& value) const {
    if (!value.is_string()) bad_value(key, value, "a string");
    return value.get<std::string>();
  }

  // `value` must be an object whose keys are all in `allowed` and that has every key of `required`.
  void object(const std::string& key, const nlohmann::json& value,
              std::initializer_list<const char*> allowed,
              std::initializer_list<const char*> required) const;

 private:
  std::string path_;
};

}  // namespace etalon::app
