#include "verify/engine.hpp"

#include "verify/mujoco_closed_loop.hpp"
#include "verify/simbody_closed_loop.hpp"

namespace etalon {

const char* to_string(Engine engine) {
  switch (engine) {
    case Engine::simbody: return "simbody";
    case Engine::mujoco: return "mujoco";
  }
  return "unknown";
}

const std::vector<Engine>& engines() {
  static const std::vector<Engine> all{Engine::simbody, Engine::mujoco};
  return all;
}

std::optional<Engine> engine_named(std::string_view name) {
  for (Engine e : engines())
    if (name == to_string(e)) return e;
  return std::nullopt;
}

ClosedLoopStats run_on_engine(Engine engine, const ClosedLoopConfig& config, const ClosedLoopObserver& observer) {
  return engine == Engine::mujoco ? run_mujoco_closed_loop(config, observer) : run_closed_loop(config, observer);
}

std::string integration_of(Engine engine, const ClosedLoopConfig& config) {
  if (engine == Engine::mujoco) return mujoco_integration(config);
  return to_string(config.integrator);
}

}  // namespace etalon
