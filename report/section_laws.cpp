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

void laws_html(std::ostream& h, const std::vector<ProofRow>& proof_rows, const std::vector<symbolic::ErrataRow>& errata_rows,
               const std::vector<CrosscheckResult>& results) {
  h << "<h2 id=\"laws\">Laws, one by one</h2>\n";
  for (const ProofRow& p : proof_rows) {
    h << "<section id=\"" << html("law_section_" + p.id) << "\"><h3>" << html(p.id + " " + p.equations) << "</h3>\n<p>Proof: "
      << (p.proved ? "proved" : "<span class=\"bad\">NOT proved</span>") << ", reference form " << html(p.form) << ", "
      << p.agreeing << "/" << p.witness_points << " witness points, " << number("%.2f", p.seconds) << " s. Prints:";
    const std::vector<std::string> own = cited_equations(p.equations);
    std::set<std::string> linked;
    for (const symbolic::ErrataRow& r : errata_rows) {
      const bool mine = r.source == p.id || std::find(own.begin(), own.end(), r.equation) != own.end();
      if (!mine || !linked.insert(r.equation + r.status).second) continue;
      h << " <a href=\"#" << errata_anchor(r.equation) << "\">" << html(r.equation) << "</a> "
        << (r.status == "agrees" ? html(r.status) : "<span class=\"bad\">" + html(r.status) + "</span>") << ";";
    }
    h << " Cross-check:";
    for (const CrosscheckResult& r : results)
      if (r.law == p.id)
        h << " <a href=\"#" << html(safe_id("", r.law + "_" + r.regime)) << "\">" << html(r.regime) << "</a> "
          << number("%.1e", r.max_mu_error) << (r.passed() ? "" : " <span class=\"bad\">EXCEEDS</span>") << ";";
    h << "</p>\n";
    for (const CrosscheckResult& r : results)
      if (r.law == p.id) {
        const std::string name = safe_id("", r.law + "_" + r.regime);
        h << "<img class=\"thumb\" src=\"" << html(url("plots/" + name + ".svg", true)) << "\" alt=\"" << html(name) << "\">";
      }
    h << "</section>\n";
  }
}

}  // namespace etalon::report
