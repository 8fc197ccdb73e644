#pragma once
// Boost.Odeint, included in one place: its steppers copy default-constructed std::array scratch
// members that are never read, and GCC flags those copies as uninitialized. Silenced for this
// header only.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#pragma GCC diagnostic ignored "-Wuninitialized"
#include <boost/numeric/odeint.hpp>
#pragma GCC diagnostic pop
