#pragma once
// The envelope of scenario_envelope.hpp for command-line numbers: CLI11 validators that refuse a
// value that is not a finite number within the bound (nan, inf, 1e20 for --duration), naming the
// bound. Their refusals are usage errors (exit 2, CLI11's message).
#include "etalon/runtime/scenario/scenario_envelope.hpp"

#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace etalon::app {

// A finite number in (lo, hi] (lo_open) or [lo, hi].
inline CLI::Validator bounded_number(double lo, double hi, bool lo_open, const std::string& unit) {
  char range[96];
  std::snprintf(range, sizeof range, "%s%g, %g]%s%s", lo_open ? "(" : "[", lo, hi, unit.empty() ? "" : " ",
                unit.c_str());
  const std::string bound = range;
  return CLI::Validator(
      [=](std::string& text) -> std::string {
        char* end = nullptr;
        const double x = std::strtod(text.c_str(), &end);
        const bool number = !text.empty() && end && *end == '\0';
        if (number && std::isfinite(x) && (lo_open ? x > lo : x >= lo) && x <= hi) return "";
        return "must be a finite number in " + bound + ", got '" + text + "'";
      },
      "NUMBER in " + bound);
}

// --duration: (0, max_duration_s] s.
inline CLI::Validator duration_check() {
  return bounded_number(0, envelope::max_duration_s, true, "s");
}

}  // namespace etalon::app
