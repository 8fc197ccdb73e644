#pragma once
// A verb's --json output (verify, errata, program-equations): declared in its output set before
// the verb's work (output_files.hpp), written after it, with any other output of the set.
#include "app/cli/output_files.hpp"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <string>

namespace etalon::app {

struct JsonOutput {
  OutputFiles files;
  std::string temporary;   // "" when --json was not given
  JsonOutput(const CLI::Option* option, const std::string& path) {
    if (option->count()) temporary = files.add("--json", path);
  }
  void write(const nlohmann::json& j) {   // commits the set: the JSON and any other output declared in it
    if (!temporary.empty()) write_json_file(temporary, j);
    files.commit();
  }
};

}  // namespace etalon::app
