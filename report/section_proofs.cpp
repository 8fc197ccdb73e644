#include "report/report_sections.hpp"

#include "report/page_text.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace etalon::report {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;
}  // namespace

std::vector<ProofRow> proofs(const std::vector<std::string>& laws, int witness_points, const ProgressFactory& progress_to) {
  std::vector<const symbolic::Law*> selected;
  if (laws.empty()) selected = symbolic::law_catalogue();
  for (const auto& key : laws) selected.push_back(&symbolic::find_law(key));
  Progress progress(progress_to, "report proofs", selected.size());
  std::vector<ProofRow> rows;
  for (const symbolic::Law* l : selected) {
    progress.begin(l->id() + " " + l->equations());
    const auto start = std::chrono::steady_clock::now();
    const symbolic::ProofReport r = symbolic::prove_closed_loop(*l, {}, witness_points);
    bool agrees = true;
    for (const auto& e : symbolic::compare_with_derivation(*l, {}, false)) agrees = agrees && e.agrees;
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    rows.push_back({r.law_id, r.equations, r.reference_form, s, r.witness_points - r.witness_nonzero,
                    r.witness_points, r.proved() && agrees});
    progress.end(rows.back().proved ? "proved" : "NOT proved");
  }
  return rows;
}

bool proofs_html(std::ostream& h, const std::vector<ProofRow>& proof_rows, const std::vector<symbolic::ErrataRow>& errata_rows) {
  bool ok = true;
  h << "<h2 id=\"proofs_section\">Proofs</h2>\n<table id=\"proofs\"><thead><tr><th>law</th><th>equations</th>"
       "<th>reference form</th><th>seconds</th><th>witness points (zero residual)</th><th>verdict</th>"
       "</tr></thead><tbody>\n";
  for (const ProofRow& p : proof_rows) {
    ok = ok && p.proved;
    h << "<tr><td>" << html(p.id) << "</td><td>" << html(p.equations) << "</td><td>" << reference_form_html(errata_rows, p.form)
      << "</td><td>" << number("%.2f", p.seconds) << "</td><td>" << p.agreeing << "/" << p.witness_points
      << "</td><td" << (p.proved ? ">proved" : " class=\"bad\">NOT proved") << "</td></tr>\n";
  }
  h << "</tbody></table>\n";
  return ok;
}

}  // namespace etalon::report
