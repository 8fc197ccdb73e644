#include "app/verbs/baselines_command.hpp"

#include "app/cli/exit_status.hpp"
#include "app/cli/output_files.hpp"
#include "etalon/runtime/flight/baseline.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

namespace etalon::app {

CLI::App* add_baselines_command(CLI::App& app) {
  struct Options {
    std::string json;
    CLI::Option* o_json = nullptr;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("baselines", "list the classical baselines a scenario's \"law\" can name");
  opt->o_json = cmd->add_option("--json", opt->json, "write the list as JSON");
  cmd->callback([opt] {
    int status = kOk;
    try {
      OutputFiles out;
      const std::string json_file = opt->o_json->count() ? out.add("--json", opt->json) : "";
      nlohmann::json list = nlohmann::json::array();
      for (const Baseline* b : baselines()) {
        const std::string name = "baseline:" + b->id();
        std::printf("%-34s %s (%s)\n", name.c_str(), b->description().c_str(), b->citation().c_str());
        list.push_back({{"name", name},
                        {"id", b->id()},
                        {"description", b->description()},
                        {"citation", b->citation()},
                        {"hysteresis", b->has_hysteresis()}});
      }
      if (!json_file.empty()) write_json_file(json_file, nlohmann::json{{"baselines", list}});
      out.commit();
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "etalon baselines: %s\n", e.what());
      status = kBadInput;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "etalon baselines: internal error: %s\n", e.what());
      status = kInternalError;
    }
    if (status != kOk) throw CLI::RuntimeError(status);
  });
  return cmd;
}

}  // namespace etalon::app
