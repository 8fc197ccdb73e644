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

std::vector<symbolic::ErrataRow> errata(const std::string& json_path) {
  if (json_path.empty()) return symbolic::errata_table();
  const std::string shown = "--errata-json '" + terminal_text(json_path, kEchoPathChars) + "'";
  if (!std::ifstream(json_path)) throw std::invalid_argument(shown + " cannot be read");
  // Bounded, a key twice in one object refused (json_document.hpp).
  const json j = read_json_file("--errata-json", json_path);
  if (!j.is_object() || !j.contains("table") || !j["table"].is_array() || j["table"].empty())
    throw std::invalid_argument(shown + " has no non-empty \"table\" (write it with etalon errata --json)");
  std::vector<symbolic::ErrataRow> rows;
  for (const auto& r : j["table"]) {
    symbolic::ErrataRow row;
    for (const auto& [field, target] : std::vector<std::pair<const char*, std::string*>>{
             {"equation", &row.equation}, {"part", &row.part}, {"source", &row.source},
             {"status", &row.status}, {"difference", &row.difference}, {"corrected", &row.corrected},
             {"reading", &row.reading}, {"checked", &row.checked}, {"printed", &row.printed},
             {"derived", &row.derived}, {"corrected_form", &row.corrected_form}}) {
      if (!r.contains(field) || !r[field].is_string())
        throw std::invalid_argument(shown + ": a row's \"" + field +
                                    "\" is missing or not a string");
      *target = r[field].get<std::string>();
    }
    rows.push_back(row);
  }
  return rows;
}

void errata_html(std::ostream& h, const std::vector<symbolic::ErrataRow>& errata_rows) {
  h << "<h2 id=\"errata_section\">Errata</h2>\n<p>Each numbered formula of secs. 1, 2, 5 against the "
       "derivation (an erratum is a finding, not a failure).</p>\n" << errata_table_html(errata_rows);
}

}  // namespace etalon::report
