#pragma once
// Every include below breaks a rule for runtime/flight/ (line numbers are in layering_expect).
#include <ginac/ginac.h>
#include "../design/x.hpp"
#include "runtime/simulation/simulation.hpp"
#include <boost/numeric/odeint.hpp>
#include <Simbody.h>
#include <mujoco/mujoco.h>
