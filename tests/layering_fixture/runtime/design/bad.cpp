// runtime/design/ is built on flight only.
#include "runtime/flight/quaternion.hpp"
#include "runtime/simulation/closed_loop.hpp"
