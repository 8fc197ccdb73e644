#pragma once
// `etalon errata --latex FILE --markdown FILE [--check]`: the errata table as a document a reviewer
// can cite — one table, one row per formula: equation, status, source and part, the formula as
// printed, the correct form (the corrected formula that agrees, or "as printed"), printed − derived
// (each rendered by symbolic/latex_form.hpp; a long one reduced on the unit spheres and collected
// by its rate terms), the reading of the transcription. The
// LaTeX file is standalone (article, longtable, amsmath: Debian's texlive-latex-base); the Markdown
// file uses GitHub's $…$ math. --check compares the named files with what would be written and
// names each stale one (exit 1), as `generate --check` does for generated/.
#include "app/cli/output_files.hpp"
#include "symbolic/errata_table.hpp"

#include <string>
#include <vector>

namespace etalon::app {

std::string errata_latex(const std::vector<symbolic::ErrataRow>& rows);
std::string errata_markdown(const std::vector<symbolic::ErrataRow>& rows);

struct ErrataDocuments {
  std::string latex, markdown;   // paths; "" for none
  bool check = false;
};

// A document declared in a run's output set: its option, path and temporary.
struct ErrataDocument {
  std::string option, path, temporary;
};

// Declares the documents in `out` before the work (none with --check); writes them to their
// temporaries (the caller commits `out`).
std::vector<ErrataDocument> declare_errata_documents(const ErrataDocuments& docs, OutputFiles& out);
void write_errata_documents(const std::vector<ErrataDocument>& declared, const std::vector<symbolic::ErrataRow>& rows);

// --check: each named file against what would be written; kCheckFailed naming each stale or
// missing one on stderr, else kOk.
int check_errata_documents(const ErrataDocuments& docs, const std::vector<symbolic::ErrataRow>& rows);

}  // namespace etalon::app
