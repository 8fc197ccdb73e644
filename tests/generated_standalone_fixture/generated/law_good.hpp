// Fixture for generated_standalone_detects: standard headers only, self-contained (compiles).
#pragma once
#include <cmath>
inline double law_good(double x) { return std::sqrt(x); }
