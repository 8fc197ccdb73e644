#pragma once
// `etalon generate [--check] [--root DIR]`: writes DIR/generated/ from the laws (codegen.hpp),
// printing each file and each kernel's operation count; --check only compares and names each stale
// file on stderr (exit 1).
#include <CLI/CLI.hpp>

#include <string>

namespace etalon::app {

struct GenerateOptions {
  std::string root;   // the repository root holding generated/ (etalon.cpp: ETALON_SOURCE_DIR)
  bool check = false;
};

CLI::App* add_generate_command(CLI::App& app, GenerateOptions& options);
int run_generate(const GenerateOptions& options);

}  // namespace etalon::app
