#include "app/verbs/program_equations_command.hpp"

#include "app/cli/json_output.hpp"
#include "symbolic/program_equations.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>

namespace etalon::app {
namespace {
using nlohmann::json;
}  // namespace

CLI::App* add_program_equations_command(CLI::App& app, ProgramEquationsOptions& o) {
  CLI::App* program_equations =
      app.add_subcommand("program-equations", "check the program-motion formulas of sec. 4 against (4.1)");
  o.json_option = program_equations->add_option("--json", o.json, "write the rows as JSON");
  return program_equations;
}

// Sec. 4: the program-motion formulas against (4.1); rows for the errata table.
int run_program_equations(const ProgramEquationsOptions& o) {
  JsonOutput json_out(o.json_option, o.json);
  json rows = json::array();
  bool ok = true;
  std::printf("%-22s %-18s %-8s %s\n", "equation", "part", "status", "checked");
  for (const auto& r : symbolic::check_program_equations()) {
    ok = ok && r.agrees();
    std::printf("%-22s %-18s %-8s %s%s\n", r.equation.c_str(), r.part.c_str(), r.status.c_str(), r.checked.c_str(),
                r.agrees() ? "" : ("; printed - derived = " + r.difference).c_str());
    rows.push_back({{"equation", r.equation}, {"part", r.part}, {"status", r.status},
                    {"difference", r.difference}, {"reading", r.reading}, {"checked", r.checked}});
  }
  json_out.write({{"program_equations", rows}});
  std::printf("program-equations: %s\n", ok ? "every printed formula agrees" : "a printed formula differs");
  return ok ? 0 : 1;
}

}  // namespace etalon::app
