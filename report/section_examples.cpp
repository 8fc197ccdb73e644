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
// A campaign file (a top-level "laws"), which a directory's scenarios leave to --campaign.
bool campaign_file(const std::string& path) {
  try {
    const nlohmann::json j = read_json_file("scenario file", path);
    return j.is_object() && j.contains("laws");
  } catch (const std::invalid_argument&) {
    return false;  // the scenario reader names its fault
  }
}

// The scenario files named by --scenario: a file, or every *.json of a directory (sorted) but
// its campaign files.
std::vector<std::string> scenario_files(const std::vector<std::string>& args) {
  std::vector<std::string> files;
  for (const std::string& a : args) {
    if (fs::is_directory(a)) {
      std::vector<std::string> in_dir;
      for (const auto& e : fs::directory_iterator(a))
        if (e.path().extension() == ".json" && !campaign_file(e.path().string())) in_dir.push_back(e.path().string());
      if (in_dir.empty())
        throw std::invalid_argument("--scenario '" + terminal_text(a, kEchoPathChars) + "': the directory has no .json file");
      std::sort(in_dir.begin(), in_dir.end());
      files.insert(files.end(), in_dir.begin(), in_dir.end());
    } else if (fs::is_regular_file(a)) {
      files.push_back(a);
    } else {
      throw std::invalid_argument("--scenario '" + terminal_text(a, kEchoPathChars) + "': no such file or directory");
    }
  }
  return files;
}

// The tracking stream a scenario file reads ("program.csv", relative to the file), or "".
std::string tracking_csv(const std::string& scenario) {
  try {
    const json j = read_json_file("scenario file", scenario);   // the scenario reader names its faults
    const json& csv = j.at("program").at("csv");
    if (!csv.is_string()) return {};
    fs::path p = csv.get<std::string>();
    return (p.is_relative() ? fs::path(scenario).parent_path() / p : p).string();
  } catch (const std::exception&) {
    return {};
  }
}

}  // namespace

void load_examples(const std::vector<std::string>& scenarios, double duration, std::vector<ExampleRun>& examples,
                   std::vector<BaselineExample>& baseline_examples, std::vector<std::string>& inputs) {
  for (const std::string& f : scenario_files(scenarios)) {   // a malformed file: named, exit 2
    ScenarioCase c = load_case(f, duration);
    if (c.baseline)
      baseline_examples.push_back({f, std::move(c), std::nullopt, std::nullopt, std::nullopt, ""});
    else
      examples.push_back({f, safe_id("scenario_" + std::to_string(examples.size() + 1) + "_", fs::path(f).stem().string()),
                          std::move(c), std::nullopt, "", {}, {}, {}});
    inputs.push_back(f);
    if (const std::string csv = tracking_csv(f); !csv.empty()) inputs.push_back(csv);
  }
}

void fly_baseline_examples(std::vector<BaselineExample>& baseline_examples, const ProgressFactory& progress_to) {
  if (!baseline_examples.empty()) {
    Progress progress(progress_to, "report baseline examples", baseline_examples.size());
    for (BaselineExample& e : baseline_examples) {
      progress.begin(e.c.law_name());
      fly_baseline_example(e);
      progress.end(e.passed() ? "ok" : "FAILED");
    }
  }
}

void run_examples(std::vector<ExampleRun>& examples, const fs::path& dir, std::string& script, const ProgressFactory& progress_to) {
  if (!examples.empty()) {
    Progress progress(progress_to, "report examples", examples.size());
    for (ExampleRun& e : examples) {
      progress.begin(e.id);
      const Law& law = e.c.setup.law;
      std::vector<std::pair<std::string, std::string>> runs;
      try {
        FlownRun flown = fly(e.c);
        if (flown.diverged) {
          e.divergence = flown.diverged->message;
        } else {
          e.runtime = std::move(flown);
          const std::string data = "data/" + e.id + "_runtime.dat";
          write_trace(trace_of(*e.runtime), *e.c.program, law, e.id + " runtime", dir / data);
          runs.emplace_back(data, e.c.rate_hz > 0 ? "runtime, OnboardController at " + number("%g", e.c.rate_hz) + " Hz"
                                                  : std::string("runtime closed loop"));
        }
      } catch (const ControllerDivergence& d) {
        e.divergence = d.what();
      }
      e.simbody = crosscheck_on_engine(e.c, Engine::simbody);
      e.mujoco = crosscheck_on_engine(e.c, Engine::mujoco);
      e.agreement = compare_engines(e.simbody, e.mujoco);
      for (const CrosscheckResult* r : {&e.simbody, &e.mujoco}) {
        const std::string data = "data/" + e.id + "_" + r->engine + ".dat";
        write_trace(trace_of(*r), *e.c.program, law, e.id + " " + r->engine, dir / data);
        runs.emplace_back(data, std::string(r == &e.simbody ? "Simbody" : "MuJoCo") + ", continuous law");
      }
      // The title names the id; the file's name is the caller's, for the page only.
      script += plot_script(runs, "plots/" + e.id + ".svg", e.id + ": " + law.id() + " " + law.equations(),
                            law.inertial_error() ? "δω_X" : "Δω_X");
      progress.end(e.passed() ? "ok" : "FAILED");
    }
  }
}

bool examples_html(std::ostream& h, const std::vector<ExampleRun>& examples) {
  bool ok = true;
  if (!examples.empty()) {
    h << "<h2 id=\"examples_section\">Example scenarios</h2>\n<p>Each scenario file run by the runtime closed loop (as <code>etalon "
         "simulate</code>: the continuous law, or the OnboardController at the file's rate) and on Simbody and "
         "MuJoCo (as <code>etalon crosscheck SCENARIO --engine all</code>: the continuous law), all against the exact transient of "
         "the law's reference form, judged by the file's <code>mu_tolerance</code>.</p>\n<table id=\"examples\">"
         "<thead><tr><th>example</th><th>law</th><th>controller</th><th>duration, s</th><th>final error, deg"
         "</th><th>max |U<sub>X</sub>|, N m</th><th>max |&mu; &minus; &mu;<sub>exact</sub>| runtime</th>"
         "<th>max |&mu; &minus; &mu;<sub>exact</sub>| Simbody</th><th>MuJoCo</th><th>max |&mu;<sub>Simbody</sub> &minus; "
         "&mu;<sub>MuJoCo</sub>|</th><th>tolerance</th><th>verdict</th></tr>"
         "</thead><tbody>\n";
    for (const ExampleRun& e : examples) {
      ok = ok && e.passed();
      const Law& law = e.c.setup.law;
      h << "<tr><td><a href=\"#" << html(url(e.id)) << "\">" << html(printable(e.path)) << "</a></td><td>"
        << html(std::string(law.id()) + " " + law.equations()) << "</td><td>"
        << (e.c.rate_hz > 0 ? number("%g Hz", e.c.rate_hz) : std::string("continuous")) << "</td><td>"
        << number("%g", e.c.duration) << "</td>";
      if (e.runtime)
        h << "<td>" << number("%.3e", e.runtime->final_error_deg) << "</td><td>" << number("%.4g", e.runtime->max_torque)
          << "</td><td>" << number("%.3e", e.runtime->max_mu_error) << "</td>";
      else
        h << "<td colspan=\"3\" class=\"bad\">diverged: " << html(e.divergence) << "</td>";
      h << "<td>" << number("%.3e", e.simbody.max_mu_error) << "</td><td>" << number("%.3e", e.mujoco.max_mu_error)
        << "</td><td>" << number("%.3e", e.agreement.max_mu_difference) << "</td><td>" << number("%.1e", e.c.mu_tolerance)
        << "</td><td" << (e.passed() ? ">within tolerance" : " class=\"bad\">FAILED") << "</td></tr>\n";
    }
    h << "</tbody></table>\n";
    for (const ExampleRun& e : examples) {
      h << "<h3 id=\"" << html(e.id) << "\">" << html(printable(e.path)) << "</h3>\n<p>"
        << html(printable(e.c.spec.description, true)) << "</p>\n<img src=\"" << html(url("plots/" + e.id + ".svg", true))
        << "\" alt=\"" << html(e.id)
        << ": error angle, rate error, torque, deviation from the exact transient\">\n";
    }
  }
  return ok;
}

bool baseline_examples_section(std::ostream& h, std::vector<BaselineExample>& baseline_examples,
                               const std::vector<ExampleRun>& examples) {
  bool ok = true;
  if (!baseline_examples.empty()) {
    if (examples.empty()) h << "<h2 id=\"examples_section\">Example scenarios</h2>\n";
    std::vector<std::string> shown;
    for (BaselineExample& e : baseline_examples) {
      ok = ok && e.passed();
      shown.push_back(printable(e.path));
    }
    h << baseline_examples_html(baseline_examples, shown);
  }
  return ok;
}

}  // namespace etalon::report
