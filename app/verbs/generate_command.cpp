#include "app/verbs/generate_command.hpp"

#include "etalon/runtime/scenario/echoed_text.hpp"
#include "symbolic/codegen.hpp"

#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace etalon::app {

CLI::App* add_generate_command(CLI::App& app, GenerateOptions& o) {
  CLI::App* generate = app.add_subcommand("generate", "write generated/ from the laws");
  generate->add_flag("--check", o.check, "only compare; exit 1 naming each stale file");
  generate->add_option("--root", o.root, "repository root holding generated/");
  return generate;
}

int run_generate(const GenerateOptions& o) {
  const std::string& root = o.root;
  if (!std::filesystem::is_directory(root + "/generated"))
    throw std::invalid_argument("--root '" + terminal_text(root, kEchoPathChars) + "' has no generated/ directory");
  if (o.check) {
    const auto stale = symbolic::stale_files(root);
    for (const auto& f : stale)
      std::fprintf(stderr, "generate --check: %s is stale (run `etalon generate`)\n", f.c_str());
    if (stale.empty()) std::printf("generate --check: generated/ is up to date\n");
    return stale.empty() ? 0 : 1;
  }
  for (const auto& f : symbolic::write_all(root)) std::printf("wrote %s\n", f.c_str());
  for (const auto& f : symbolic::generate_all())
    if (f.operations > 0) std::printf("%s: %d operations\n", f.path.c_str(), f.operations);
  return 0;
}

}  // namespace etalon::app
