#include "app/verbs/trace_command.hpp"

#include "app/cli/exit_status.hpp"
#include "app/cli/output_files.hpp"
#include "etalon/runtime/scenario/echoed_text.hpp"
#include "traceability/traceability.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace etalon::app {

CLI::App* add_trace_command(CLI::App& app, TraceOptions& o) {
  CLI::App* t = app.add_subcommand("trace", "each numbered equation to its code, errata status, kernel, runtime and tests");
  t->add_option("--json", o.json, "write the matrix as JSON");
  t->add_option("--markdown", o.markdown, "write the matrix as Markdown (docs/traceability.md)");
  t->add_flag("--check", o.check, "only compare the named files; exit 1 naming each stale one");
  t->add_option("--root", o.root, "the source tree to scan (default: this one)");
  return t;
}

int run_trace(const TraceOptions& o) {
  if (!std::filesystem::is_directory(o.root + "/symbolic") || !std::filesystem::is_directory(o.root + "/tests"))
    throw std::invalid_argument("--root '" + terminal_text(o.root, kEchoPathChars) + "' has no symbolic/ and tests/");
  if (o.check && o.json.empty() && o.markdown.empty())
    throw std::invalid_argument("trace --check: name the files to check (--json FILE, --markdown FILE)");
  OutputFiles out;
  std::string json_temp, markdown_temp;
  if (!o.check) {
    // The scanned sources are the run's inputs: an output over one of them is refused (exit 2).
    for (const std::string& f : traced_files(o.root)) out.input("scanned source", f);
    if (!o.json.empty()) json_temp = out.add("--json", o.json);
    if (!o.markdown.empty()) markdown_temp = out.add("--markdown", o.markdown);
  }
  const std::vector<EquationTrace> rows = trace_matrix(o.root, symbolic::errata_table());
  const nlohmann::json j = trace_json(rows);
  const std::string markdown = trace_markdown(rows);
  if (o.check) {
    int status = kOk;
    auto compare = [&](const std::string& option, const std::string& path, const std::string& text) {
      if (path.empty()) return;
      std::ifstream in(path, std::ios::binary);
      std::ostringstream have;
      have << in.rdbuf();
      if (!in || have.str() != text) {
        std::fprintf(stderr, "trace --check: %s is stale (run `etalon trace %s FILE`)\n",
                     terminal_text(path, kEchoPathChars).c_str(), option.c_str());
        status = kCheckFailed;
      } else {
        std::printf("trace --check: %s is up to date\n", terminal_text(path, kEchoPathChars).c_str());
      }
    };
    compare("--markdown", o.markdown, markdown);
    compare("--json", o.json, j.dump(2) + "\n");
    return status;
  }
  std::size_t untested = 0;
  std::printf("%-8s %-19s %-5s %-7s %s\n", "equation", "status", "tests", "kernels", "implemented");
  for (const EquationTrace& r : rows) {
    untested += r.tests.empty();
    const std::string where = r.implemented.empty() ? "-" : r.implemented[0].file + ":" + std::to_string(r.implemented[0].line);
    std::printf("%-8s %-19s %-5zu %-7zu %s\n", r.equation.c_str(), r.status.c_str(), r.tests.size(), r.kernels.size(),
                where.c_str());
  }
  if (!json_temp.empty()) write_json_file(json_temp, j);
  if (!markdown_temp.empty()) {
    std::ofstream m(markdown_temp, std::ios::binary);
    m << markdown;
    if (!m.flush()) throw std::runtime_error("cannot write " + terminal_text(o.markdown, kEchoPathChars));
  }
  out.commit();
  std::string list;
  for (const auto& e : j["untested"]) list += (list.empty() ? "" : ", ") + e.get<std::string>();
  std::printf("trace: %zu equations, %zu with no test%s%s\n", rows.size(), untested, untested ? ": " : "", list.c_str());
  const std::vector<std::string> problems = trace_problems(o.root, rows);
  for (const std::string& p : problems) std::fprintf(stderr, "trace: %s\n", p.c_str());
  return problems.empty() ? kOk : kCheckFailed;
}

}  // namespace etalon::app
