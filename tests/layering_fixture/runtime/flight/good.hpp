#pragma once
// Allowed in runtime/flight/: must not be named.
#include "generated/catalogue.hpp"
#include "runtime/flight/quaternion.hpp"

#include <Eigen/Core>
#include <cmath>
