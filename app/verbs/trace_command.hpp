#pragma once
// `etalon trace [--json FILE] [--markdown FILE] [--check] [--root DIR]`: the traceability matrix
// (traceability.hpp) of the source tree DIR (default: this one). Prints one line per equation and
// the equations no test cites. --check compares the named files with what would be written and
// names each stale one (exit 1), as `generate --check` does for generated/. Exit 1 also when an
// equation has no row, an implementing file does not exist or a law's equation has no test.
#include <CLI/CLI.hpp>

#include <string>

namespace etalon::app {

struct TraceOptions {
  std::string root, json, markdown;
  bool check = false;
};

CLI::App* add_trace_command(CLI::App& app, TraceOptions& options);
int run_trace(const TraceOptions& options);

}  // namespace etalon::app
