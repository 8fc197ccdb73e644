#include "traceability/traceability.hpp"

#include "symbolic/codegen.hpp"
#include "symbolic/law.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace etalon {
namespace {

namespace fs = std::filesystem;

std::pair<int, int> number_of(const std::string& equation) {
  const std::vector<int> n = symbolic::equation_numbers(equation);
  return n.size() >= 2 ? std::make_pair(n[0], n[1]) : std::make_pair(99, 99);
}

std::string equation(int section, int n) { return "(" + std::to_string(section) + "." + std::to_string(n) + ")"; }

// The scanners below are written out rather than std::regex: GCC 12 warns inside <regex> at -O1
// (the sanitized build), and the patterns are three.
bool digit(char c) { return c >= '0' && c <= '9'; }

// An equation number "(s.n)" at t[i] (one digit, a dot, one or two digits): its length, 0 if none.
std::size_t equation_at(const std::string& t, std::size_t i, int& s, int& n) {
  if (i + 5 > t.size() || t[i] != '(' || !digit(t[i + 1]) || t[i + 2] != '.' || !digit(t[i + 3])) return 0;
  std::size_t j = i + 4;
  n = t[i + 3] - '0';
  if (digit(t[j])) n = 10 * n + (t[j++] - '0');
  if (j >= t.size() || t[j] != ')') return 0;
  s = t[i + 1] - '0';
  return j + 1 - i;
}

// A dash between the two ends of a range at t[i]: "-", "–" or "—" (UTF-8); its length, 0 if none.
std::size_t dash_at(const std::string& t, std::size_t i) {
  if (i < t.size() && t[i] == '-') return 1;
  if (t.compare(i, 3, "\xE2\x80\x93") == 0 || t.compare(i, 3, "\xE2\x80\x94") == 0) return 3;
  return 0;
}

std::size_t spaces_from(const std::string& t, std::size_t i) {
  while (i < t.size() && (t[i] == ' ' || t[i] == '\t' || t[i] == '\r' || t[i] == '\n' || t[i] == '\f' || t[i] == '\v')) ++i;
  return i;
}

// Every "(s.n)" of t, left to right, not overlapping.
std::vector<std::string> named_equations(const std::string& t) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < t.size();) {
    int s = 0, n = 0;
    if (const std::size_t len = equation_at(t, i, s, n)) {
      out.push_back(t.substr(i, len));
      i += len;
    } else {
      ++i;
    }
  }
  return out;
}

// Every "law_<n>[_<n>...]" of t.
std::vector<std::string> law_names(const std::string& t) {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < t.size();) {
    std::size_t j = i + 3;
    if (t.compare(i, 3, "law") == 0)
      while (j + 1 < t.size() && t[j] == '_' && digit(t[j + 1])) {
        j += 2;
        while (j < t.size() && digit(t[j])) ++j;
      }
    if (t.compare(i, 3, "law") == 0 && j > i + 3) {
      out.push_back(t.substr(i, j - i));
      i = j;
    } else {
      ++i;
    }
  }
  return out;
}

// The source files under root/dir (sorted: the matrix must not depend on the directory order).
std::vector<fs::path> sources(const std::string& root, const std::string& dir) {
  static const std::set<std::string> kinds{".cpp", ".hpp", ".h", ".sh", ".cmake", ".txt", ".json", ".py"};
  std::vector<fs::path> out;
  const fs::path top = fs::path(root) / dir;
  if (!fs::is_directory(top)) return out;
  for (const auto& e : fs::recursive_directory_iterator(top))
    if (e.is_regular_file() && kinds.count(e.path().extension().string())) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

// Each line of a file with the equations it cites and the law ids it names.
struct Citation {
  int line;
  std::vector<std::string> equations, laws;
  std::vector<std::string> named;   // the equations written out (not only inside a range)
};

std::vector<Citation> citations(const fs::path& file, const std::set<std::string>& law_ids) {
  std::vector<Citation> out;
  std::ifstream in(file);
  std::string text;
  for (int n = 1; std::getline(in, text); ++n) {
    Citation c{n, {}, {}, {}};
    if (text.find('(') != std::string::npos) {
      c.equations = cited_equations(text);
      c.named = named_equations(text);
    }
    if (text.find("law_") != std::string::npos)
      for (const std::string& id : law_names(text))
        if (law_ids.count(id)) c.laws.push_back(id);
    if (!c.equations.empty() || !c.laws.empty()) out.push_back(c);
  }
  return out;
}

std::string relative(const fs::path& p, const std::string& root) {
  return fs::relative(p, root).generic_string();
}

// The first line of a file that names `eq`, else the first whose range covers it; 0 if none.
int first_citation(const std::vector<Citation>& cites, const std::string& eq) {
  for (const Citation& c : cites)
    if (std::find(c.named.begin(), c.named.end(), eq) != c.named.end()) return c.line;
  for (const Citation& c : cites)
    if (std::find(c.equations.begin(), c.equations.end(), eq) != c.equations.end()) return c.line;
  return 0;
}

// The line of a file that names `eq` itself; 0 if none.
int named_citation(const std::vector<Citation>& cites, const std::string& eq) {
  for (const Citation& c : cites)
    if (std::find(c.named.begin(), c.named.end(), eq) != c.named.end()) return c.line;
  return 0;
}

bool code_file(const std::string& file) {
  const std::string ext = fs::path(file).extension().string();
  return ext == ".cpp" || ext == ".hpp" || ext == ".h";
}

// The line of `needle` in root/file (the runtime entry point); 0 if absent.
int line_of(const std::string& root, const std::string& file, const std::string& needle) {
  std::ifstream in(fs::path(root) / file);
  std::string text;
  for (int n = 1; std::getline(in, text); ++n)
    if (text.find(needle) != std::string::npos) return n;
  return 0;
}

std::string joined(const std::vector<std::string>& v, const std::string& sep) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : sep) + s;
  return out;
}

}  // namespace

std::vector<std::string> cited_equations(const std::string& text) {
  // "(5.7)-(5.12)": a range in one section; "–" and "—" as UTF-8.
  std::vector<std::string> out;
  for (std::size_t i = 0; i < text.size();) {
    int s = 0, a = 0;
    const std::size_t len = equation_at(text, i, s, a);
    if (!len) {
      ++i;
      continue;
    }
    i += len;
    int s2 = 0, b2 = 0;
    const std::size_t d = spaces_from(text, i), dash = dash_at(text, d);
    const std::size_t e = dash ? spaces_from(text, d + dash) : 0;
    const std::size_t len2 = dash ? equation_at(text, e, s2, b2) : 0;
    int b = a;
    if (len2) {
      i = e + len2;
      if (s2 == s && b2 >= a && b2 - a <= 30)
        b = b2;
      else
        out.push_back(equation(s2, b2));
    }
    for (int n = a; n <= b; ++n) out.push_back(equation(s, n));
  }
  return out;
}

std::vector<std::string> traced_equations(const std::string& root) {
  std::vector<std::string> out = symbolic::paper_formulas();   // secs. 1, 2, 5
  for (int n = 1; n <= 5; ++n) out.push_back(equation(4, n));
  std::set<std::string> design;
  for (const fs::path& f : sources(root, "runtime/design"))
    for (const Citation& c : citations(f, {}))
      for (const std::string& eq : c.equations)
        if (eq.rfind("(3.", 0) == 0) design.insert(eq);
  out.insert(out.end(), design.begin(), design.end());
  std::sort(out.begin(), out.end(), [](const std::string& a, const std::string& b) { return number_of(a) < number_of(b); });
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<std::string> traced_files(const std::string& root) {
  std::vector<std::string> out;
  for (const std::string dir : {"symbolic", "runtime", "verify", "tests"})
    for (const fs::path& f : sources(root, dir)) out.push_back(f.string());
  return out;
}

std::vector<EquationTrace> trace_matrix(const std::string& root, const std::vector<symbolic::ErrataRow>& errata) {
  // The laws: the equations each covers, its file, its generated kernel.
  std::set<std::string> law_ids;
  std::map<std::string, std::vector<const symbolic::Law*>> laws_of;   // equation -> laws
  for (const symbolic::Law* law : symbolic::law_catalogue()) {
    law_ids.insert(law->id());
    for (const std::string& eq : cited_equations(law->equations())) laws_of[eq].push_back(law);
  }
  // The errata rows of a law's other prints cite their equations too ((2.15) of law_2_17).
  for (const symbolic::ErrataRow& r : errata)
    if (law_ids.count(r.source)) {
      auto& v = laws_of[r.equation];
      const symbolic::Law& law = symbolic::find_law(r.source);
      if (std::find(v.begin(), v.end(), &law) == v.end()) v.push_back(&law);
    }
  std::map<std::string, int> operations;
  for (const symbolic::GeneratedFile& f : symbolic::generate_all()) operations[f.path] = f.operations;

  // Every citation of the sources and of the tests.
  std::map<std::string, std::vector<Citation>> cites;   // relative file -> its citations
  for (const std::string dir : {"symbolic", "runtime", "verify", "tests"})
    for (const fs::path& f : sources(root, dir)) cites[relative(f, root)] = citations(f, law_ids);
  // The first code file under `prefix` naming `eq` (headers first when asked), else the first
  // whose range covers it; the build files and the errata table's own lists are not code for it.
  auto first_in = [&](const std::string& prefix, const std::string& eq, bool headers_first) {
    std::vector<SourceLine> found;
    for (int pass = 0; pass < 4 && found.empty(); ++pass)
      for (const auto& [file, c] : cites) {
        if (file.rfind(prefix, 0) != 0 || !code_file(file) || file.rfind("symbolic/errata_table", 0) == 0) continue;
        if (headers_first && (pass % 2 == 0) != (fs::path(file).extension() == ".hpp")) continue;
        if (!headers_first && pass % 2 == 1) continue;
        const int line = pass < 2 ? named_citation(c, eq) : first_citation(c, eq);
        if (line) {
          found.push_back({file, line, ""});
          break;
        }
      }
    return found;
  };
  const std::string runtime_law = "runtime/flight/law.hpp";
  const int find_line = line_of(root, runtime_law, "static Law find(");

  std::vector<EquationTrace> rows;
  for (const std::string& eq : traced_equations(root)) {
    EquationTrace row{eq, {}, "no errata row", {}, {}, {}, {}};
    for (const symbolic::Law* law : laws_of[eq]) {
      // __FILE__ as the build wrote it (absolute, or relative to the build tree under ccache).
      const std::string source = fs::path(symbolic::law_source_file(*law)).generic_string();
      const auto at = source.rfind("symbolic/laws/");
      const std::string file = at == std::string::npos ? relative(source, root) : source.substr(at);
      const auto c = cites.find(file);
      row.implemented.push_back({file, c == cites.end() ? 0 : first_citation(c->second, eq), law->id()});
      const std::string kernel = "generated/" + law->id() + ".hpp";
      if (operations.count(kernel)) row.kernels.emplace_back(kernel, operations[kernel]);
      if (find_line) row.runtime.push_back({runtime_law, find_line, "Law::find(\"" + law->id() + "\")"});
    }
    if (row.implemented.empty())
      for (const std::string prefix : {"symbolic/", "runtime/", "verify/"})
        if (row.implemented.empty()) row.implemented = first_in(prefix, eq, false);
    if (row.runtime.empty()) row.runtime = first_in("runtime/", eq, true);
    // Its errata rows: the worst status over them.
    std::set<std::string> statuses;
    for (const symbolic::ErrataRow& r : errata)
      if (r.equation == eq) {
        statuses.insert(r.status);
        if (std::find(row.checked_by.begin(), row.checked_by.end(), r.source) == row.checked_by.end())
          row.checked_by.push_back(r.source);
      }
    for (const char* s : {"agrees", "not self-contained", "differs"})
      if (statuses.count(s)) row.status = s;
    // The tests citing it or a law implementing it.
    std::set<std::string> tests;
    for (const auto& [file, cs] : cites) {
      if (file.rfind("tests/", 0) != 0) continue;
      for (const Citation& c : cs) {
        bool hit = std::find(c.equations.begin(), c.equations.end(), eq) != c.equations.end();
        for (const symbolic::Law* law : laws_of[eq])
          hit = hit || std::find(c.laws.begin(), c.laws.end(), law->id()) != c.laws.end();
        if (hit) {
          tests.insert(file);
          break;
        }
      }
    }
    row.tests.assign(tests.begin(), tests.end());
    rows.push_back(row);
  }
  return rows;
}

std::vector<std::string> trace_problems(const std::string& root, const std::vector<EquationTrace>& rows) {
  std::vector<std::string> out;
  for (const std::string& eq : traced_equations(root))
    if (std::none_of(rows.begin(), rows.end(), [&](const EquationTrace& r) { return r.equation == eq; }))
      out.push_back(eq + " has no row");
  for (const EquationTrace& r : rows) {
    bool of_law = false;
    for (const SourceLine& s : r.implemented) {
      if (!fs::is_regular_file(fs::path(root) / s.file)) out.push_back(r.equation + ": " + s.file + " does not exist");
      of_law = of_law || !s.what.empty();
    }
    if (of_law && r.tests.empty()) out.push_back(r.equation + " (a law's equation) has no test");
  }
  return out;
}

nlohmann::json trace_json(const std::vector<EquationTrace>& rows) {
  using nlohmann::json;
  auto lines = [](const std::vector<SourceLine>& v) {
    json a = json::array();
    for (const SourceLine& s : v) {
      json o = {{"file", s.file}, {"line", s.line}};
      if (!s.what.empty()) o["entry"] = s.what;
      a.push_back(o);
    }
    return a;
  };
  json out = json::array(), untested = json::array();
  for (const EquationTrace& r : rows) {
    json kernels = json::array();
    for (const auto& [file, ops] : r.kernels) kernels.push_back({{"file", file}, {"operations", ops}});
    out.push_back({{"equation", r.equation}, {"implemented", lines(r.implemented)}, {"status", r.status},
                   {"checked_by", r.checked_by}, {"kernels", kernels}, {"runtime", lines(r.runtime)},
                   {"tests", r.tests}});
    if (r.tests.empty()) untested.push_back(r.equation);
  }
  return {{"rows", out}, {"untested", untested}};
}

std::string trace_markdown(const std::vector<EquationTrace>& rows) {
  auto where = [](const std::vector<SourceLine>& v) {
    std::vector<std::string> out;
    for (const SourceLine& s : v)
      out.push_back((s.what.empty() ? "" : "`" + s.what + "` ") + "[" + s.file + ":" + std::to_string(s.line) +
                    "](../" + s.file + "#L" + std::to_string(s.line) + ")");
    return out.empty() ? std::string("—") : joined(out, "<br>");
  };
  std::ostringstream t;
  std::vector<std::string> untested;
  for (const EquationTrace& r : rows)
    if (r.tests.empty()) untested.push_back(r.equation);
  t << "<!-- The traceability matrix as `etalon trace --markdown` writes it; not edited by hand. -->\n"
       "# Traceability: each numbered equation to its code, its check and its tests\n\n"
       "One row per numbered equation of Chelnokov (2002), part 2 (secs. 1, 2, 4, 5 and the sec. 3 "
       "formulas the design library cites). *Implemented*: the law of the catalogue (its file, the line "
       "citing the equation) or the first source line citing it; *status*: its rows in the "
       "[errata](errata.md); *kernel*: the generated kernel and its operation count; *runtime*: the "
       "flight library's entry point; *tests*: the files of tests/ citing the equation or its law's id.\n\n"
    << rows.size() << " equations, " << untested.size() << " with no test"
    << (untested.empty() ? "" : ": " + joined(untested, ", ")) << ".\n\n"
       "| Equation | Implemented | Status | Kernel (operations) | Runtime | Tests |\n|---|---|---|---|---|---|\n";
  for (const EquationTrace& r : rows) {
    std::vector<std::string> kernels, tests;
    for (const auto& [file, ops] : r.kernels) kernels.push_back("[" + file + "](../" + file + ") (" + std::to_string(ops) + ")");
    for (const std::string& f : r.tests) tests.push_back("[" + fs::path(f).filename().string() + "](../" + f + ")");
    const std::string status = r.status == "agrees" || r.status == "no errata row" ? r.status : "**" + r.status + "**";
    t << "| " << r.equation << " | " << where(r.implemented) << " | " << status
      << (r.checked_by.empty() ? "" : " (" + joined(r.checked_by, ", ") + ")") << " | "
      << (kernels.empty() ? "—" : joined(kernels, "<br>")) << " | " << where(r.runtime) << " | "
      << (tests.empty() ? "**no test**" : joined(tests, ", ")) << " |\n";
  }
  return t.str();
}

}  // namespace etalon
