#include "app/verbs/roots_command.hpp"

#include "app/cli/output_files.hpp"
#include "etalon/runtime/scenario/echoed_text.hpp"

#include "etalon/runtime/design/quaternion_roots.hpp"
#include "etalon/runtime/design/stability.hpp"
#include "etalon/runtime/flight/require.hpp"

#include <Eigen/Eigenvalues>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <vector>

namespace etalon::app {

namespace {

using nlohmann::json;

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

const char* verdict(bool stable) { return stable ? "stable" : "not stable"; }

json quaternion_json(const Eigen::Vector4d& z) { return {z[0], z[1], z[2], z[3]}; }

}  // namespace

Eigen::Vector4d parse_quaternion(const std::string& text, const std::string& option) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  for (std::size_t comma; (comma = text.find(',', start)) != std::string::npos; start = comma + 1)
    fields.push_back(text.substr(start, comma - start));
  fields.push_back(text.substr(start));
  if (fields.size() != 4)
    throw std::invalid_argument(option + " needs 4 comma-separated numbers (scalar part first), got " +
                                std::to_string(fields.size()) + " in '" + terminal_text(text) + "'");
  Eigen::Vector4d v;
  for (int i = 0; i < 4; ++i) {
    const std::string f = trim(fields[i]);
    double x = 0;
    const auto res = std::from_chars(f.data(), f.data() + f.size(), x);
    if (f.empty() || res.ec != std::errc() || res.ptr != f.data() + f.size())
      throw std::invalid_argument(option + " component " + std::to_string(i) + " '" + terminal_text(fields[i]) +
                                  "' is not a number (in '" + terminal_text(text) + "')");
    if (!std::isfinite(x))
      throw std::invalid_argument(option + " component " + std::to_string(i) + " must be finite, got '" +
                                  terminal_text(fields[i]) + "' (in '" + terminal_text(text) + "')");
    v[i] = x;
  }
  return v;
}

int run_roots(const Eigen::Vector4d& p, const Eigen::Vector4d& q, const std::string& json_path) {
  const QuaternionRoots r = quaternion_roots(p, q);
  const StabilityVerdict v = stability_tests(p, q, r);
  const HurwitzDeterminants h = hurwitz_determinants(characteristic_quartic(p, q));
  const double s315 = sufficient_3_15_lhs(p, q);

  // Eigenvalues of (1.11)'s first-order form, computed independently of the roots.
  const Eigen::EigenSolver<Eigen::Matrix<double, 8, 8>> es(first_order_matrix(p, q), false);
  std::vector<std::complex<double>> ev(es.eigenvalues().data(), es.eigenvalues().data() + 8);
  std::sort(ev.begin(), ev.end(), [](auto a, auto b) {
    return a.real() != b.real() ? a.real() > b.real() : a.imag() > b.imag();
  });
  const bool eig_stable = ev.front().real() < 0;

  std::printf("gains p = %s, q = %s\n", format_vector(p).c_str(), format_vector(q).c_str());
  std::printf("roots of (3.9) z^2 + p*z + q = 0 (%s; relative residual %.1e):\n", to_string(r.structure),
              r.residual);
  std::printf("  z1 = %s\n  z2 = %s\n", format_vector(r.z1).c_str(), format_vector(r.z2).c_str());
  if (r.structure == RootStructure::sphere)
    std::printf("  (real p, q with p0^2 < 4 q0: every %s + %s n, |n| = 1, is a root)\n",
                format_number(r.z1[0]).c_str(), format_number(r.z1.tail<3>().norm()).c_str());
  std::printf("stability of mu = mu' = 0 (sec. 3.2):\n");
  std::printf("  roots:          %-11s (z10 = %.6g, z20 = %.6g; stable iff both < 0)\n", verdict(v.roots),
              r.z1[0], r.z2[0]);
  std::printf("  Routh-Hurwitz:  %-11s (D1 = 2 p0 = %.6g, D2 = %.6g, D3 = %.6g; stable iff all > 0)\n",
              verdict(v.routh_hurwitz), h.d1, h.d2, h.d3);
  std::printf("  (3.15):         %-11s (p0 = %.6g, left-hand side %.6g; both > 0 suffice)\n",
              v.sufficient_3_15 ? "holds" : "not met", p[0], s315);
  std::printf("eigenvalues of the 8x8 first-order form of (1.11):\n");
  for (const auto& e : ev) std::printf("  %+.12g %+.12g i\n", e.real(), e.imag());
  std::printf("transient (3.8): e^{z_i t} = e^{z_i0 t} [cos(|z_iv| t) + z_iv/|z_iv| sin(|z_iv| t)]\n");
  json decay = json::array(), freq = json::array();
  for (const Eigen::Vector4d* z : {&r.z1, &r.z2}) {
    const double d = -(*z)[0], w = z->tail<3>().norm();
    std::printf("  root %d: decay rate %.12g 1/s%s, frequency %.12g rad/s\n", z == &r.z1 ? 1 : 2, d,
                d > 0 ? "" : " (grows)", w);
    decay.push_back(d);
    freq.push_back(w);
  }
  const double slowest = std::min(-r.z1[0], -r.z2[0]);
  std::printf("  slowest decay rate %.12g 1/s\n", slowest);
  const bool agree = v.roots == v.routh_hurwitz && v.roots == eig_stable;
  std::printf("verdict: %s\n", verdict(v.routh_hurwitz));
  if (!agree)
    std::printf("note: the tests disagree (roots %d, Routh-Hurwitz %d, eigenvalues %d): a near-marginal pair\n",
                v.roots, v.routh_hurwitz, eig_stable);

  if (!json_path.empty()) {
    json eigen = json::array();
    for (const auto& e : ev) eigen.push_back({e.real(), e.imag()});
    const json out = {
        {"p", quaternion_json(p)},
        {"q", quaternion_json(q)},
        {"roots", {quaternion_json(r.z1), quaternion_json(r.z2)}},
        {"root_structure", to_string(r.structure)},
        {"residual", r.residual},
        {"eigenvalues", eigen},
        {"stable", v.routh_hurwitz},
        {"tests", {{"roots", v.roots}, {"routh_hurwitz", v.routh_hurwitz}, {"sufficient_3_15", v.sufficient_3_15}}},
        {"hurwitz_determinants", {h.d1, h.d2, h.d3, h.d4}},
        {"sufficient_3_15_lhs", s315},
        {"decay_rates", decay},
        {"frequencies", freq},
    };
    write_json_file(json_path, out);
  }
  return 0;
}

CLI::App* add_roots_command(CLI::App& app) {
  struct Options {
    std::string p, q, json;
    CLI::Option* o_json = nullptr;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("roots", "quaternion gains: roots of (3.9), stability tests, eigenvalues");
  cmd->add_option("--p", opt->p, "P0,P1,P2,P3: the gain p of (1.3), scalar first")->required();
  cmd->add_option("--q", opt->q, "Q0,Q1,Q2,Q3: the gain q of (1.3), scalar first")->required();
  opt->o_json = cmd->add_option("--json", opt->json, "write the report as JSON");
  cmd->callback([opt] {
    int status = 0;
    try {
      OutputFiles out;   // --json: checked before any work, written after it
      const std::string json_file = opt->o_json->count() ? out.add("--json", opt->json) : "";
      status = run_roots(parse_quaternion(opt->p, "--p"), parse_quaternion(opt->q, "--q"), json_file);
      out.commit();
    } catch (const std::invalid_argument& e) {
      std::fprintf(stderr, "etalon roots: %s\n", e.what());
      status = kRootsBadInput;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "etalon roots: internal error: %s\n", e.what());
      status = kInternalError;
    }
    if (status != 0) throw CLI::RuntimeError(status);
  });
  return cmd;
}

}  // namespace etalon::app
