#pragma once
// The report's mathematics: the errata table with every formula as LaTeX (symbolic/latex_form.hpp)
// typeset in the browser by KaTeX, copied from Debian's libjs-katex into the report so the page
// works offline; a difference too long to read shown reduced and collected, the full one behind a
// <details> toggle; and the traceability matrix (traceability/traceability.hpp). The TeX is written as
// the text of <span class="math"> elements (HTML-escaped), which one script hands to katex.render;
// without KaTeX the page shows the TeX source and says so.
#include "traceability/traceability.hpp"
#include "symbolic/errata_table.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace etalon::report {

// Where libjs-katex installs KaTeX.
inline const char* const kKatexDir = "/usr/share/javascript/katex";

// Copies katex.min.js, katex.min.css and its fonts into dir/katex; false (nothing copied) when
// libjs-katex is not installed.
bool copy_katex(const std::filesystem::path& dir, const std::filesystem::path& from = kKatexDir);

// The <head> lines (stylesheet, script) when KaTeX was copied.
std::string katex_head(bool have_katex);
// The script at the end of <body> typesetting every .math element (or the note that it is not).
std::string katex_render_script(bool have_katex);

// The errata table: formula, status, source, part, the formula as printed, the derivation's form
// of it, printed − derived, the correct form (the corrected formula, typeset), the reading.
std::string errata_table_html(const std::vector<symbolic::ErrataRow>& rows);
// The id of an equation's first errata row: "(2.13)" -> "errata_2_13" (letters, digits, _ only).
std::string errata_anchor(const std::string& equation);
// The reference form `form` ("(1.4)") as a formula: the reading of its errata row (sec. 1, the
// overdots the transcription lost restored), typeset; the label alone when there is none.
std::string reference_form_html(const std::vector<symbolic::ErrataRow>& rows, const std::string& form);
// The traceability matrix as a table (id "traceability").
std::string traceability_html(const std::vector<EquationTrace>& rows);

}  // namespace etalon::report
