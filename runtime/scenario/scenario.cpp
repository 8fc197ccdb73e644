#include "etalon/runtime/scenario/scenario.hpp"

namespace etalon {

RunSpec load_scenario(const std::string& path) { return load_case(path); }

RunSpec load_scenario(const nlohmann::json& scenario, const std::string& path) { return load_case_json(path, scenario); }

}  // namespace etalon
