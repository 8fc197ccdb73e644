#pragma once
// Typed reading of one scenario file's JSON values: every failure is std::invalid_argument
// "scenario file 'PATH': key \"KEY\" must be EXPECTED, got VALUE", KEY the full dotted path of the
// field ("program.eccentricity"), PATH and VALUE as terminal_text.hpp echoes them (escaped, elided,
// depth-limited). Shared by the design keys (design_scenario.cpp) and the case keys
// (case_scenario.cpp) of the one scenario schema (docs/scenario.md).
#include "etalon/runtime/scenario/echoed_text.hpp"

#include <nlohmann/json.hpp>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <stdexcept>
#include <string>

namespace etalon {

class FileError {
 public:
  explicit FileError(const std::string& path) : path_(path) {}
  const std::string& path() const noexcept { return path_; }
  [[noreturn]] void fail(const std::string& what) const {
    throw std::invalid_argument("scenario file '" + terminal_text(path_, kEchoPathChars) + "': " + what);
  }
  [[noreturn]] void bad_value(const std::string& key, const nlohmann::json& value,
                              const std::string& expected) const {
    fail("key \"" + terminal_text(key) + "\" must be " + expected + ", got " + echo_json(value));
  }
  [[noreturn]] void bad_key(const std::string& key, const std::string& what) const {
    fail("key \"" + terminal_text(key) + "\" " + what);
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

  // Runs `build`, turning the runtime's refusal (std::invalid_argument, which names the quantity)
  // into one naming the file and `key`. The refusal may quote the user's text (a tracking CSV's
  // header or field): it is escaped as terminal_text does and shortened beyond 1000 characters.
  template <class F>
  auto checked(const std::string& key, F&& build) const -> decltype(build()) {
    try {
      return build();
    } catch (const std::invalid_argument& e) {
      fail("key \"" + terminal_text(key) + "\": " + terminal_text(e.what(), 1000));
    }
  }

  // A number in [lo, hi] (lo_open: (lo, hi]); `unit` follows the bound in the message.
  double number_in(const std::string& key, const nlohmann::json& value, double lo, double hi,
                   const char* unit, bool lo_open = false) const {
    const double x = number(key, value);
    if (lo_open ? !(x > lo && x <= hi) : !(x >= lo && x <= hi))
      bad_value(key, value, std::string("in ") + (lo_open ? "(" : "[") + format_bound(lo) + ", " +
                                format_bound(hi) + "]" + (*unit ? " " : "") + unit);
    return x;
  }
  double magnitude(const std::string& key, const nlohmann::json& value, double max, const char* unit) const {
    return number_in(key, value, -max, max, unit);
  }

  // Each component finite with |x_i| <= max, and the Euclidean norm <= max.
  template <std::size_t N>
  std::array<double, N> bounded(const std::string& key, const nlohmann::json& value, double max,
                                const char* what, const char* unit) const {
    const auto a = numbers<N>(key, value);
    double sq = 0;
    for (double x : a) sq += std::abs(x) <= max ? x * x : INFINITY;
    if (!(std::sqrt(sq) <= max))
      bad_value(key, value, std::string(what) + " of magnitude at most " + format_bound(max) + (*unit ? " " : "") + unit);
    return a;
  }
  Eigen::Vector3d bounded_vector(const std::string& key, const nlohmann::json& value, double max,
                                 const char* unit) const {
    const auto a = bounded<3>(key, value, max, "a vector [x, y, z]", unit);
    return {a[0], a[1], a[2]};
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
  static std::string format_bound(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", x);
    return buf;
  }
  std::string path_;
};

}  // namespace etalon
