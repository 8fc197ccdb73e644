#pragma once
// The traceability matrix: one row per numbered equation of the paper — (1.1)-(1.16), (2.1)-(2.28),
// the (3.x) the design library cites, (4.1)-(4.5), (5.1)-(5.16) — joining what already knows it:
//   implemented  the laws of the catalogue whose equations cover it (their file, the line that
//                cites it), else the first source line of symbolic/, runtime/, verify/ that cites it;
//   status       its errata rows (errata_table.hpp): agrees, differs, not self-contained, or
//                "no errata row" (the sec. 3 formulas, checked by their tests only);
//   kernel       the generated kernel of each such law and its operation count (codegen.hpp);
//   runtime      runtime::Law::find(id) for a law, else the first line of runtime/ citing it;
//   tests        the files of tests/ citing the equation (a range (5.7)-(5.12) cites each) or
//                the id of a law implementing it — the tests declare what they exercise.
// Nothing in it is kept by hand: the sources are scanned under `root` each time. A library of its
// own on the symbolic one (the catalogue, the errata table, the generated kernels), outside the
// directories it scans; `etalon trace` writes it, `etalon report` shows it.
#include "symbolic/errata_table.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace etalon {

struct SourceLine {
  std::string file;   // relative to the root
  int line = 0;
  std::string what;   // a law id, a function, or "" for a comment
};

struct EquationTrace {
  std::string equation;
  std::vector<SourceLine> implemented;
  std::string status;                      // "agrees", "differs", "not self-contained", "not checked"
  std::vector<std::string> checked_by;     // the errata rows' sources (law ids, "lemma", "sec. 1", ...)
  std::vector<std::pair<std::string, int>> kernels;   // generated file, operations
  std::vector<SourceLine> runtime;
  std::vector<std::string> tests;          // files under tests/
};

// The equations of the matrix, in numeric order ((3.x): those cited under runtime/design/).
std::vector<std::string> traced_equations(const std::string& root);

std::vector<EquationTrace> trace_matrix(const std::string& root, const std::vector<symbolic::ErrataRow>& errata);

// Every file trace_matrix and trace_problems read under `root` (the sources of symbolic/, runtime/,
// verify/ and tests/): the inputs of `etalon trace`, which no output of it may be.
std::vector<std::string> traced_files(const std::string& root);

// What the matrix must hold: a row for every traced equation, every implementing file existing,
// and a test for every equation of a law; one message per failure.
std::vector<std::string> trace_problems(const std::string& root, const std::vector<EquationTrace>& rows);

nlohmann::json trace_json(const std::vector<EquationTrace>& rows);
std::string trace_markdown(const std::vector<EquationTrace>& rows);

// The equations in `text`: each "(s.n)", and every one of a range "(s.a)-(s.b)" (also with – or —).
std::vector<std::string> cited_equations(const std::string& text);

}  // namespace etalon
