#pragma once
// The rigid-body engines a law is closed on: Simbody (simbody_closed_loop.hpp) and MuJoCo
// (mujoco_closed_loop.hpp), one configuration and one observer for both (closed_loop.hpp).
#include "verify/closed_loop.hpp"

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace etalon {

enum class Engine { simbody, mujoco };
const char* to_string(Engine engine);             // "simbody", "mujoco"
std::optional<Engine> engine_named(std::string_view name);
const std::vector<Engine>& engines();             // every engine, Simbody first

// Runs `config` on `engine` (run_closed_loop or run_mujoco_closed_loop).
ClosedLoopStats run_on_engine(Engine engine, const ClosedLoopConfig& config, const ClosedLoopObserver& observer);

// The integration `engine` makes of `config`: Simbody's integrator ("RungeKuttaMerson", to
// config.accuracy), MuJoCo's step ("RK4, h = 0.001 s").
std::string integration_of(Engine engine, const ClosedLoopConfig& config);

}  // namespace etalon
