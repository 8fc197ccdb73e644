#include "app/verbs/errata_command.hpp"

#include "app/cli/exit_status.hpp"
#include "app/cli/json_output.hpp"
#include "app/cli/output_files.hpp"
#include "symbolic/characteristic_polynomial.hpp"
#include "symbolic/errata_document.hpp"
#include "symbolic/errata_table.hpp"

#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace etalon::app {
namespace {
using nlohmann::json;
using symbolic::ErrataRow;

// A document declared in a run's output set: its option, path and temporary.
struct ErrataDocument {
  std::string option, path, temporary;
};

std::string document_text(const std::string& kind, const std::vector<ErrataRow>& rows) {
  return kind == "--latex" ? symbolic::errata_latex(rows) : symbolic::errata_markdown(rows);
}

// The documents declared in `out` before the work (none with --check), then written to their
// temporaries (the caller commits `out`).
std::vector<ErrataDocument> declare_errata_documents(const ErrataDocuments& docs, OutputFiles& out) {
  std::vector<ErrataDocument> declared;
  if (docs.check) return declared;
  if (!docs.latex.empty()) declared.push_back({"--latex", docs.latex, out.add("--latex", docs.latex)});
  if (!docs.markdown.empty()) declared.push_back({"--markdown", docs.markdown, out.add("--markdown", docs.markdown)});
  return declared;
}

void write_errata_documents(const std::vector<ErrataDocument>& declared, const std::vector<ErrataRow>& rows) {
  for (const ErrataDocument& d : declared) {
    std::ofstream o(d.temporary, std::ios::binary);
    o << document_text(d.option, rows);
    if (!o.flush()) throw std::runtime_error("cannot write " + d.path);
  }
}

// --check: each named file against what would be written; kCheckFailed naming each stale or missing
// one on stderr, else kOk.
int check_errata_documents(const ErrataDocuments& docs, const std::vector<ErrataRow>& rows) {
  int status = kOk;
  for (const auto& [option, path] : {std::make_pair(std::string("--latex"), docs.latex),
                                     std::make_pair(std::string("--markdown"), docs.markdown)}) {
    if (path.empty()) continue;
    std::ifstream in(path, std::ios::binary);
    std::ostringstream have;
    have << in.rdbuf();
    if (!in || have.str() != document_text(option, rows)) {
      std::fprintf(stderr, "errata --check: %s is stale (run `etalon errata %s FILE`)\n", path.c_str(), option.c_str());
      status = kCheckFailed;
    } else {
      std::printf("errata --check: %s is up to date\n", path.c_str());
    }
  }
  return status;
}

}  // namespace

CLI::App* add_errata_command(CLI::App& app, ErrataOptions& o) {
  CLI::App* errata = app.add_subcommand("errata", "compare the printed formulas with the derivation");
  CLI::Option* json_option = errata->add_option("--json", o.json, "write the report as JSON");
  o.json_option = json_option;
  errata->add_option("--latex", o.documents.latex, "write the table as a standalone LaTeX document");
  errata->add_option("--markdown", o.documents.markdown, "write the table as Markdown (GitHub math)");
  errata->add_flag("--check", o.documents.check, "only compare the named documents; exit 1 naming each stale one")
      ->excludes(json_option);
  return errata;
}

int run_errata(const ErrataOptions& o) {
  JsonOutput json_out(o.json_option, o.json);
  const ErrataDocuments& docs = o.documents;
  if (docs.check && docs.latex.empty() && docs.markdown.empty())
    throw std::invalid_argument("errata --check: name the documents to check (--latex FILE, --markdown FILE)");
  const std::vector<ErrataDocument> documents = declare_errata_documents(docs, json_out.files);
  // The paper's errata for secs. 1, 2 and 5: one row per numbered formula and print.
  const std::vector<symbolic::ErrataRow> errata_rows = symbolic::errata_table();
  if (docs.check) return check_errata_documents(docs, errata_rows);
  json table = json::array();
  bool lemmas_hold = true;
  std::printf("%-8s %-19s %-14s %s\n", "formula", "status", "source", "part / difference / reading");
  for (const symbolic::ErrataRow& r : errata_rows) {
    if (r.source == "lemma" && r.status != "agrees") lemmas_hold = false;
    std::printf("%-8s %-19s %-14s %s\n", r.equation.c_str(), r.status.c_str(), r.source.c_str(),
                r.part.c_str());
    if (!r.difference.empty())
      std::printf("%-8s %-19s %-14s %s %s\n", "", "", "",
                  r.status == "differs" ? "printed - derived =" : "", r.difference.c_str());
    if (!r.corrected.empty()) std::printf("%-43s corrected: %s (agrees)\n", "", r.corrected.c_str());
    if (!r.reading.empty()) std::printf("%-43s reading: %s\n", "", r.reading.c_str());
    table.push_back({{"equation", r.equation}, {"part", r.part}, {"source", r.source},
                     {"status", r.status}, {"difference", r.difference}, {"corrected", r.corrected},
                     {"reading", r.reading}, {"checked", r.checked}, {"printed", r.printed},
                     {"derived", r.derived}, {"corrected_form", r.corrected_form}});
  }
  // Sec. 3 identities the transient formulas rest on, checked by expansion.
  json identities = json::array();
  const symbolic::CharacteristicSymbols sym;
  const GiNaC::matrix m_printed = symbolic::printed_matrix_1_13(sym.p);
  const GiNaC::matrix m_product = symbolic::left_product_matrix(sym.p);
  bool m_agrees = true;
  for (unsigned i = 0; i < 4; ++i)
    for (unsigned j = 0; j < 4; ++j) m_agrees = m_agrees && (m_printed(i, j) - m_product(i, j)).is_zero();
  const auto square = symbolic::prove_characteristic_square(sym, symbolic::printed_quartic(sym.p, sym.q, sym.s));
  const std::pair<std::string, bool> rows[] = {
      {"(1.13) m(x) as printed = the matrix of x∘y", m_agrees},
      {"sec. 3.2 det(s^2 E + s m(p) + m(q)) = [printed quartic]^2, p∘p read as p∘p̄ (bar lost)",
       square.proved}};
  for (const auto& [what, holds] : rows) {
    std::printf("%-8s %s\n", holds ? "holds" : "FAILS", what.c_str());
    identities.push_back({{"identity", what}, {"holds", holds}});
  }
  write_errata_documents(documents, errata_rows);
  json_out.write({{"table", table}, {"identities", identities}});
  for (const ErrataDocument& d : documents) std::printf("errata: wrote %s\n", d.path.c_str());
  // An erratum is a finding; a failing lemma or identity is a failure.
  return square.proved && m_agrees && lemmas_hold ? 0 : 1;
}

}  // namespace etalon::app
