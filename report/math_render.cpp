#include "report/math_render.hpp"

#include "report/page_text.hpp"
#include "symbolic/latex_form.hpp"

#include <set>
#include <sstream>
#include <system_error>

namespace etalon::report {
namespace {

namespace fs = std::filesystem;

std::string escaped(const std::string& s) { return html(s); }

// TeX as the text of an element: escaped, so it is data for katex.render, never markup.
std::string math(const std::string& tex) { return "<span class=\"math\">" + escaped(tex) + "</span>"; }

std::string prose(const std::string& s) {
  std::string out;
  for (const symbolic::ProsePiece& p : symbolic::prose_pieces(s)) out += p.math ? math(p.text) : escaped(p.text);
  return out;
}

std::string components(const std::vector<symbolic::LatexComponent>& parts, bool readable) {
  std::string out;
  for (const symbolic::LatexComponent& c : parts) out += "<div>" + math(c.lead + (readable ? c.readable : c.full)) + "</div>";
  return out;
}

// A formula cell: each component typeset; one too long to read reduced on the unit spheres and
// collected, in full behind a toggle; text that is no formula (e.g. "lacks C(v)") as prose.
std::string formula_cell(const std::string& text, const std::string& source,
                         std::size_t readable_above = symbolic::kReadableAbove) {
  if (text.empty()) return "";
  const auto parts = symbolic::latex_components(text, symbolic::error_frame_of(source), readable_above);
  if (!parts && text.size() > symbolic::kLongestFormulaText)
    return "<div class=\"note\">by components, too long to typeset: see <code>etalon errata --json</code></div>";
  if (!parts) return prose(text);
  if (!symbolic::too_long_to_read(*parts)) return components(*parts, false);
  return components(*parts, true) + "<div class=\"note\">on the unit spheres, collected by rate terms</div>"
         "<details><summary>in full</summary>" + components(*parts, false) + "</details>";
}

std::string correction_cell(const symbolic::ErrataRow& r) {
  if (r.corrected.empty()) return "";
  return formula_cell(r.corrected_form, r.source, symbolic::kPrintedReadableAbove) + "<div>" + prose(r.corrected) + " (agrees)</div>";
}

std::string source_line(const SourceLine& s) {
  return (s.what.empty() ? "" : "<code>" + escaped(s.what) + "</code> ") + escaped(s.file + ":" + std::to_string(s.line));
}

}  // namespace

bool copy_katex(const fs::path& dir, const fs::path& from) {
  if (!fs::is_regular_file(from / "katex.min.js") || !fs::is_regular_file(from / "katex.min.css")) return false;
  fs::create_directories(dir / "katex" / "fonts");
  for (const char* f : {"katex.min.js", "katex.min.css"}) fs::copy_file(from / f, dir / "katex" / f);
  for (const auto& e : fs::directory_iterator(from / "fonts"))
    if (e.is_regular_file() || e.is_symlink()) fs::copy_file(fs::canonical(e.path()), dir / "katex" / "fonts" / e.path().filename());
  return true;
}

std::string katex_head(bool have_katex) {
  if (!have_katex) return "";
  return "<link rel=\"stylesheet\" href=\"katex/katex.min.css\">\n<script src=\"katex/katex.min.js\"></script>\n";
}

std::string katex_render_script(bool have_katex) {
  if (!have_katex)
    return "<p class=\"bad\">The formulas are shown as TeX: KaTeX (Debian package libjs-katex) was not installed "
           "when this page was written.</p>\n";
  return "<script>document.querySelectorAll('.math').forEach(function (e) {"
         " katex.render(e.textContent, e, {throwOnError: false}); });</script>\n";
}

std::string errata_anchor(const std::string& equation) {
  std::string out = "errata";
  bool gap = true;  // each run of digits follows one "_"
  for (char c : equation) {
    if (c >= '0' && c <= '9') {
      if (gap) out += '_';
      out += c;
      gap = false;
    } else {
      gap = true;
    }
  }
  return out;
}

std::string reference_form_html(const std::vector<symbolic::ErrataRow>& rows, const std::string& form) {
  for (const symbolic::ErrataRow& r : rows) {
    if (r.equation != form || r.source != "sec. 1" || r.reading.empty()) continue;
    const std::string prefix = "overdots restored: ";  // the form itself follows
    const std::string text = r.reading.rfind(prefix, 0) == 0 ? r.reading.substr(prefix.size()) : r.reading;
    return escaped(form) + " " + prose(text);
  }
  return escaped(form);
}

std::string errata_table_html(const std::vector<symbolic::ErrataRow>& rows) {
  std::ostringstream h;
  h << "<table id=\"errata\"><thead><tr><th>formula</th><th>status</th><th>source</th><th>part</th>"
       "<th>as printed</th><th>the derivation's form</th><th>printed &minus; derived</th><th>correct form</th>"
       "<th>reading</th></tr></thead><tbody>\n";
  std::set<std::string> anchored;   // the first row of each equation is its anchor (#errata_2_13)
  for (const symbolic::ErrataRow& r : rows)
    h << "<tr" << (anchored.insert(r.equation).second ? " id=\"" + errata_anchor(r.equation) + "\"" : "") << "><td>" << escaped(r.equation) << "</td><td"
      << (r.status == "agrees" ? ">" : " class=\"bad\">") << escaped(r.status) << "</td><td>" << escaped(r.source)
      << "</td><td>" << prose(r.part) << "</td><td class=\"printed\">" << formula_cell(r.printed, r.source, symbolic::kPrintedReadableAbove)
      << "</td><td class=\"derived\">" << formula_cell(r.derived, r.source, symbolic::kPrintedReadableAbove)
      << "</td><td class=\"difference\">" << formula_cell(r.difference, r.source)
      << "</td><td class=\"correction\">" << correction_cell(r)
      << "</td><td class=\"reading\">" << prose(r.reading) << "</td></tr>\n";
  h << "</tbody></table>\n";
  return h.str();
}

std::string traceability_html(const std::vector<EquationTrace>& rows) {
  std::ostringstream h;
  h << "<table id=\"traceability\"><thead><tr><th>equation</th><th>implemented</th><th>status</th>"
       "<th>kernel (operations)</th><th>runtime</th><th>tests</th></tr></thead><tbody>\n";
  for (const EquationTrace& r : rows) {
    std::string implemented, runtime, kernels, tests;
    for (const SourceLine& s : r.implemented) implemented += (implemented.empty() ? "" : "<br>") + source_line(s);
    for (const SourceLine& s : r.runtime) runtime += (runtime.empty() ? "" : "<br>") + source_line(s);
    for (const auto& [file, ops] : r.kernels)
      kernels += (kernels.empty() ? "" : "<br>") + escaped(file) + " (" + std::to_string(ops) + ")";
    for (const std::string& t : r.tests) tests += (tests.empty() ? "" : ", ") + escaped(fs::path(t).filename().string());
    h << "<tr><td>" << escaped(r.equation) << "</td><td>" << (implemented.empty() ? "&mdash;" : implemented) << "</td><td"
      << (r.status == "differs" || r.status == "not self-contained" ? " class=\"bad\">" : ">") << escaped(r.status)
      << "</td><td>" << (kernels.empty() ? "&mdash;" : kernels) << "</td><td>" << (runtime.empty() ? "&mdash;" : runtime)
      << "</td><td" << (tests.empty() ? " class=\"bad\">no test" : ">" + tests) << "</td></tr>\n";
  }
  h << "</tbody></table>\n";
  return h.str();
}

}  // namespace etalon::report
