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

std::vector<EquationTrace> traceability_rows(const std::string& source_root, const std::vector<symbolic::ErrataRow>& errata_rows) {
  std::vector<EquationTrace> trace_rows;
  if (fs::is_directory(fs::path(source_root) / "symbolic") && fs::is_directory(fs::path(source_root) / "tests"))
    trace_rows = trace_matrix(source_root, errata_rows);
  return trace_rows;
}

void traceability_section_html(std::ostream& h, const std::vector<EquationTrace>& trace_rows) {
  if (!trace_rows.empty())
    h << "<h2 id=\"traceability_matrix\">Traceability</h2>\n<p>Each numbered equation to the code implementing it, "
         "its errata status, its generated kernel, its runtime entry and the tests citing it (etalon trace).</p>\n"
      << traceability_html(trace_rows);
}

}  // namespace etalon::report
