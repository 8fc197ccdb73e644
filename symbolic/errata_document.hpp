#pragma once
// The errata table as a document a reviewer can cite — one table, one row per formula: equation,
// status, source and part, the formula as printed, the correct form (the corrected formula that
// agrees, or "as printed"), printed − derived (each rendered by latex_form.hpp; a long one reduced
// on the unit spheres and collected by its rate terms), the reading of the transcription. The
// LaTeX document is standalone (article, longtable, amsmath: Debian's texlive-latex-base); the
// Markdown one uses GitHub's $…$ math. docs/errata.tex and docs/errata.md are these documents.
#include "symbolic/errata_table.hpp"

#include <string>
#include <vector>

namespace etalon::symbolic {

std::string errata_latex(const std::vector<ErrataRow>& rows);
std::string errata_markdown(const std::vector<ErrataRow>& rows);

}  // namespace etalon::symbolic
