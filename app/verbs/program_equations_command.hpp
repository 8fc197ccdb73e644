#pragma once
// `etalon program-equations [--json FILE]`: the program-motion formulas of sec. 4 against (4.1)
// (program_equations.hpp), one row per formula; the rows of the errata table. Exit 1 if a printed
// formula differs.
#include <CLI/CLI.hpp>

#include <string>

namespace etalon::app {

struct ProgramEquationsOptions {
  std::string json;
  const CLI::Option* json_option = nullptr;
};

CLI::App* add_program_equations_command(CLI::App& app, ProgramEquationsOptions& options);
int run_program_equations(const ProgramEquationsOptions& options);

}  // namespace etalon::app
