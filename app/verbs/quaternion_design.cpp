#include "app/verbs/quaternion_design.hpp"

#include "app/cli/exit_status.hpp"
#include "app/cli/output_files.hpp"
#include "etalon/runtime/design/modal_design.hpp"
#include "etalon/runtime/design/quaternion_roots.hpp"
#include "etalon/runtime/design/stability.hpp"

#include <Eigen/Eigenvalues>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace etalon::app {
namespace {

std::vector<double> vec(const Eigen::Vector4d& v) { return {v[0], v[1], v[2], v[3]}; }

}  // namespace

int run_quaternion_design(const Eigen::Vector4d& z1, const Eigen::Vector4d& z2, const std::string& json_path) {
  const QuaternionGainPair g = gains_from_roots(z1, z2);   // std::invalid_argument names z1, z2
  const QuaternionRoots roots = quaternion_roots(g.p, g.q);
  const StabilityVerdict v = stability_tests(g.p, g.q, roots);
  const Eigen::EigenSolver<Eigen::Matrix<double, 8, 8>> es(first_order_matrix(g.p, g.q));
  const double max_re = es.eigenvalues().real().maxCoeff();
  const bool stable = v.roots && v.routh_hurwitz;
  std::printf("quaternion gains of (1.3)/(1.4) from the roots z1, z2 of (3.9):\n");
  std::printf("  p = %.12g %+.12g i1 %+.12g i2 %+.12g i3\n", g.p[0], g.p[1], g.p[2], g.p[3]);
  std::printf("  q = %.12g %+.12g i1 %+.12g i2 %+.12g i3\n", g.q[0], g.q[1], g.q[2], g.q[3]);
  std::printf("  roots recomputed by (3.10)-(3.13): z1 = (%.10g, %.10g, %.10g, %.10g), "
              "z2 = (%.10g, %.10g, %.10g, %.10g), residual %.1e\n",
              roots.z1[0], roots.z1[1], roots.z1[2], roots.z1[3], roots.z2[0], roots.z2[1], roots.z2[2],
              roots.z2[3], roots.residual);
  std::printf("  stability: roots %s, Routh-Hurwitz %s, sufficient (3.15) %s; max Re of the 8x8 "
              "eigenvalues of (1.11) %.6g\n",
              v.roots ? "stable" : "UNSTABLE", v.routh_hurwitz ? "stable" : "UNSTABLE",
              v.sufficient_3_15 ? "holds" : "does not hold", max_re);
  std::printf("design: %s\n", stable ? "stable quaternion gains" : "UNSTABLE or marginal: choose roots with z_i0 < 0");
  if (!json_path.empty()) {
    const nlohmann::json j = {
        {"mode", "quaternion_roots"}, {"p", vec(g.p)}, {"q", vec(g.q)},
        {"roots", {vec(roots.z1), vec(roots.z2)}}, {"roots_residual", roots.residual},
        {"stable", stable},
        {"tests", {{"roots", v.roots}, {"routh_hurwitz", v.routh_hurwitz}, {"sufficient_3_15", v.sufficient_3_15}}},
        {"max_real_eigenvalue", max_re}};
    write_json_file(json_path, j);
  }
  return stable ? 0 : kDesignUnstable;
}

}  // namespace etalon::app
