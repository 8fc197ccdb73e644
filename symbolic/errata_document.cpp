#include "symbolic/errata_document.hpp"

#include "symbolic/latex_form.hpp"

#include <sstream>

namespace etalon::symbolic {
namespace {

std::string tex_text(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '\\': out += "\\textbackslash{}"; break;
      case '{': case '}': case '$': case '&': case '#': case '_': case '%': out += '\\', out += c; break;
      case '^': out += "\\^{}"; break;
      case '~': out += "\\~{}"; break;
      case '<': out += "$<$"; break;
      case '>': out += "$>$"; break;
      default: out += c;
    }
  }
  return out;
}

std::string markdown_text(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '|' || c == '*' || c == '_' || c == '\\' || c == '`' || c == '<' || c == '>' || c == '[' ||
        c == ']' || c == '$')
      out += '\\';
    out += c;
  }
  return out;
}

// Inline math that may break after its operators: no \left( \right) groups.
std::string breakable(std::string tex) {
  for (const std::string from : {"\\left(", "\\right)"}) {
    const std::string to = from == "\\left(" ? "(" : ")";
    for (std::size_t at = tex.find(from); at != std::string::npos; at = tex.find(from, at))
      tex.replace(at, from.size(), to);
  }
  return tex;
}

enum class Format { latex, markdown };

std::string prose(const std::string& s, Format f) {
  std::string out;
  for (const ProsePiece& p : prose_pieces(s))
    out += p.math ? "$" + p.text + "$" : (f == Format::latex ? tex_text(p.text) : markdown_text(p.text));
  return out;
}

// A formula cell: each component as a formula (collected when too long), else the text.
std::string formula(const std::string& text, const std::string& source, Format f,
                    std::size_t readable_above = kReadableAbove) {
  if (text.empty()) return "";
  const auto parts = latex_components(text, error_frame_of(source), readable_above);
  if (!parts && text.size() > kLongestFormulaText)
    return std::string(f == Format::latex ? "\\emph{" : "*") + "by components, too long to typeset: see etalon errata --json" +
           (f == Format::latex ? "}" : "*");
  if (!parts) return prose(text, f);
  std::string out;
  const bool collected = too_long_to_read(*parts);
  for (const LatexComponent& c : *parts) {
    if (!out.empty()) out += f == Format::latex ? "\\newline " : "<br>";
    out += "$" + c.lead + breakable(c.readable) + "$";
  }
  if (collected)
    out += f == Format::latex ? "\\newline {\\footnotesize (on the unit spheres, by rate terms)}"
                              : "<br>(on the unit spheres, by rate terms)";
  return out;
}

// The correct form: the corrected formula (and its label) where one was found, "as printed" for a
// formula that agrees.
std::string correction(const ErrataRow& r, Format f) {
  if (r.status == "agrees") return r.printed.empty() ? "" : f == Format::latex ? "\\emph{as printed}" : "*as printed*";
  if (r.corrected.empty()) return "";
  const std::string label = prose(r.corrected, f) + " (agrees)";
  if (r.corrected_form.empty()) return label;
  return formula(r.corrected_form, r.source, f, kPrintedReadableAbove) + (f == Format::latex ? "\\newline " : "<br>") + label;
}

std::string part_of(const ErrataRow& r, Format f) {
  return prose(r.source, f) + (r.part.empty() ? "" : (f == Format::latex ? "\\newline " : "<br>") + prose(r.part, f));
}

}  // namespace

std::string errata_latex(const std::vector<ErrataRow>& rows) {
  std::ostringstream t;
  t << "% The errata of Chelnokov (2002), part 2, as `etalon errata --latex` writes them; not edited by hand.\n"
       "\\documentclass[10pt]{article}\n"
       "\\usepackage[a4paper,landscape,margin=1cm]{geometry}\n"
       "\\usepackage{amsmath,amssymb,longtable,array}\n"
       "\\newcolumntype{P}[1]{>{\\raggedright\\arraybackslash}p{#1}}\n"
       "\\begin{document}\n"
       "\\section*{Errata: each numbered formula against the derivation}\n"
       "Every numbered formula of secs.~1, 2, 4 and 5 of part~2, checked by computer algebra (GiNaC) "
       "against the control derived from its reference form, or the identity or lemma it states. "
       "The printed form is the formula as printed (a law's step in the law's other quantities: "
       "$\\nu^*$, the rate error, $\\omega_X$, the gains; a form of sec.~1 its left-hand side). "
       "A difference is \\emph{printed $-$ derived}; $n$, $d$ are the error coordinates "
       "($\\nu$, $\\delta\\omega_\\xi$ or $\\nu^*$, $\\Delta\\omega_X$).\n\n"
       "{\\footnotesize\\setlength{\\tabcolsep}{3pt}\n"
       "\\begin{longtable}{P{1.3cm}P{1.7cm}P{2.6cm}P{6.5cm}P{4.6cm}P{6.2cm}P{3.2cm}}\n"
       "Equation & Status & Source, part & Printed form & Correct form & Printed $-$ derived & Reading \\\\ \\hline\n"
       "\\endhead\n";
  for (const ErrataRow& r : rows)
    t << tex_text(r.equation) << " & " << (r.status == "agrees" ? tex_text(r.status) : "\\textbf{" + tex_text(r.status) + "}")
      << " & " << part_of(r, Format::latex) << " & " << formula(r.printed, r.source, Format::latex, kPrintedReadableAbove) << " & "
      << correction(r, Format::latex) << " & " << formula(r.difference, r.source, Format::latex) << " & "
      << prose(r.reading, Format::latex) << " \\\\ \\hline\n";
  t << "\\end{longtable}\n}\n\\end{document}\n";
  return t.str();
}

std::string errata_markdown(const std::vector<ErrataRow>& rows) {
  std::ostringstream t;
  t << "<!-- The errata as `etalon errata --markdown` writes them; not edited by hand. -->\n"
       "# Errata: each numbered formula against the derivation\n\n"
       "Every numbered formula of secs. 1, 2, 4 and 5 of part 2, checked by computer algebra (GiNaC) "
       "against the control derived from its reference form, or the identity or lemma it states. "
       "The printed form is the formula as printed (a law's step in the law's other quantities: "
       "$\\nu^{*}$, the rate error, $\\omega_X$, the gains; a form of sec. 1 its left-hand side). "
       "A difference is *printed − derived*; $n$, $d$ are the error coordinates "
       "($\\nu$, $\\delta\\omega_\\xi$ or $\\nu^{*}$, $\\Delta\\omega_X$). The same table as LaTeX: "
       "[errata.tex](errata.tex).\n\n"
       "| Equation | Status | Source, part | Printed form | Correct form | Printed − derived | Reading |\n"
       "|---|---|---|---|---|---|---|\n";
  for (const ErrataRow& r : rows)
    t << "| " << markdown_text(r.equation) << " | " << (r.status == "agrees" ? r.status : "**" + r.status + "**")
      << " | " << part_of(r, Format::markdown) << " | " << formula(r.printed, r.source, Format::markdown, kPrintedReadableAbove) << " | "
      << correction(r, Format::markdown) << " | " << formula(r.difference, r.source, Format::markdown) << " | "
      << prose(r.reading, Format::markdown) << " |\n";
  return t.str();
}

}  // namespace etalon::symbolic
