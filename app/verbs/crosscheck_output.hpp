#pragma once
// What `etalon crosscheck` prints and writes of a case: the JSON of one engine's run, of the
// engines' agreement, of a case on every engine, and the table lines.
#include "verify/every_engine.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace etalon::app {

// --engine: "simbody", "mujoco" or "all".
struct EngineChoice {
  bool all = false;
  Engine engine = Engine::simbody;  // when !all
};
EngineChoice engine_choice(const std::string& value);  // std::invalid_argument naming another value

// One engine's run: the figures crosscheck --json has always given, with "engine".
nlohmann::json engine_json(const CrosscheckResult& r);
nlohmann::json agreement_json(const EngineAgreement& a);
nlohmann::json runtime_json(const RuntimeLoopFigure& r, double tolerance);
// A case on the runtime loop and both engines: the case, then "runtime", "simbody", "mujoco",
// "simbody_vs_mujoco", "status".
nlohmann::json every_engine_json(const EveryEngineCrosscheck& r);

// The table of --engine all: its header, and one case's line.
void print_every_engine_header();
void print_every_engine_line(const EveryEngineCrosscheck& r);

}  // namespace etalon::app
