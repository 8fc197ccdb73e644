#pragma once
// generated/: standard headers and generated/ only.
#include <array>
#include "generated/law.hpp"
#include <Eigen/Core>
#include "symbolic/law.hpp"
