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

Trace trace_of(const CrosscheckResult& r) {
  Trace out;
  for (const CrosscheckRow& row : r.rows)
    out.push_back({row.t, Eigen::Quaterniond(row.q[0], row.q[1], row.q[2], row.q[3]), row.w, row.u, row.mu, row.ref});
  return out;
}

Trace trace_of(const FlownRun& r) {
  Trace out;
  for (std::size_t k = 0; k < r.samples.size(); ++k) {
    const LoopSample& s = r.samples[k];
    out.push_back({s.t, s.lambda, s.omega_x, s.torque, s.mu, r.exact_mu[k]});
  }
  return out;
}

void write_trace(const Trace& trace, const ProgramMotion& program, const Law& law, const std::string& id,
                 const std::filesystem::path& path) {
  std::ofstream out(path);
  out << "# t phi_deg rate_error u1 u2 u3 mu_deviation  (" << id << ")\n";
  auto positive = [](double x) { return x > 0 ? number("%.10e", x) : std::string("NaN"); };
  for (const TraceRow& row : trace) {
    const ProgramSample p = program.at(row.t);
    const Eigen::Quaterniond nu = p.lambda.conjugate() * row.lambda;   // ν* = λ̄°∘λ
    const double phi = error_deg(row.lambda, p.lambda);
    const Eigen::Vector3d rate_error = law.inertial_error()
                                           ? Eigen::Vector3d(row.omega_x - p.omega_z)               // δω_X
                                           : Eigen::Vector3d(row.omega_x - nu.conjugate() * p.omega_z);  // Δω_X
    out << number("%.6f", row.t) << ' ' << positive(phi) << ' ' << number("%.10e", rate_error.norm()) << ' '
        << number("%.10e", row.torque[0]) << ' ' << number("%.10e", row.torque[1]) << ' '
        << number("%.10e", row.torque[2]) << ' ' << positive((row.mu - row.exact_mu).norm()) << '\n';
  }
  if (!out) throw std::runtime_error("cannot write '" + path.string() + "'");
}

std::string plot_script(const std::vector<std::pair<std::string, std::string>>& runs, const std::string& svg,
                        const std::string& title, const std::string& rate_name) {
  const bool legend = runs.size() > 1;
  auto each = [&](const std::string& columns, const char* style) {
    std::string p = "plot ";
    for (std::size_t k = 0; k < runs.size(); ++k)
      p += (k ? ", " : "") + gnuplot_file(runs[k].first) + " using " + columns + " with lines " + style + " dt " +
           std::to_string(k + 1) + (legend ? " title " + gp(runs[k].second) : std::string(" notitle"));
    return p + "\n";
  };
  std::ostringstream s;
  s << "set encoding utf8\nset terminal svg size 960,640 dynamic font 'sans,10'\n"
    << "set output " << gnuplot_file(svg) << "\n"
    << "set multiplot layout 2,2 title " << gp(title) << " noenhanced\n"
    << "set grid\nset xlabel 't, s'\nset key noenhanced\n"
    << "set logscale y\nset format y '10^{%L}'\n"
    << "set title 'error angle φ, deg (log scale)'\n" << each("1:2", "lw 1.5")
    << "unset logscale y\nset format y '%g'\n"
    << "set title " << gp("rate error |" + rate_name + "|, rad/s") << "\n" << each("1:3", "lw 1.5");
  if (legend) {
    s << "set title '|U_X|, N m'\n" << each("1:(sqrt($4**2+$5**2+$6**2))", "lw 1.5");
  } else {
    s << "set title 'torque U_X, N m'\n"
      << "plot " << gnuplot_file(runs[0].first) << " using 1:4 with lines title 'U_1', '' using 1:5 with lines title 'U_2', "
      << "'' using 1:6 with lines title 'U_3'\n";
  }
  s << "set logscale y\nset format y '10^{%L}'\n"
    << "set title '|μ_{sim} − μ_{exact}| (log scale)'\n" << each("1:7", "lw 1.5")
    << "unset multiplot\nunset output\n";
  return s.str();
}

}  // namespace etalon::report
