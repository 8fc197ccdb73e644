#pragma once
// `etalon errata [--json FILE] [--latex FILE] [--markdown FILE] [--check]`: the paper's errata for
// secs. 1, 2 and 5, one row per numbered formula and print (errata_table.hpp), and the sec. 3
// identities the transient formulas rest on ((1.13), the characteristic square of sec. 3.2). An
// erratum is a finding (exit 0); a failing lemma or identity exits 1. --latex, --markdown write the
// table as documents (errata_document.hpp); --check compares the named files with what would be
// written and names each stale one (exit 1), as `generate --check` does for generated/.
#include <CLI/CLI.hpp>

#include <string>

namespace etalon::app {

struct ErrataDocuments {
  std::string latex, markdown;   // paths; "" for none
  bool check = false;
};

struct ErrataOptions {
  std::string json;
  ErrataDocuments documents;
  const CLI::Option* json_option = nullptr;
};

CLI::App* add_errata_command(CLI::App& app, ErrataOptions& options);
int run_errata(const ErrataOptions& options);

}  // namespace etalon::app
