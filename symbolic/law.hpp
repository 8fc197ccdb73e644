#pragma once
// A control law as the paper prints it, in structured form. Adding a law is one file in laws/ that
// implements this interface and registers itself; the prover, the errata report and the code
// generator take every law from the catalogue.
#include "symbolic/reference_form.hpp"
#include "symbolic/straight_line_program.hpp"

#include <string>
#include <vector>

namespace etalon::symbolic {

// The step symbols of a law's outputs.
struct LawOutputs {
  Vec3 stabilizing; // δε_X or Δε_X, the stabilizing acceleration
  Vec3 eps_x;       // ε_X, the required absolute angular acceleration
  Vec3 torque;      // U_X
  ex s_dot;         // ṡ
  ex omega0_dot;    // ω̇0
};

class Law {
 public:
  virtual ~Law() = default;
  virtual std::string id() const = 0;          // file and function name, e.g. "law_5_7_5_12"
  virtual std::string equations() const = 0;   // e.g. "(5.7)-(5.12)"
  virtual std::string title() const = 0;
  virtual ReferenceForm reference_form() const = 0;
  // Gains of the reference form the law claims (scalar gains: p = p0, q = q0).
  virtual Quat p(const ControlledBody& b) const { return Quat::from_scalar(b.p0); }
  virtual Quat q(const ControlledBody& b) const { return Quat::from_scalar(b.q0); }
  // The printed law as steps of `program` over the symbols of `body`.
  virtual LawOutputs build(const ControlledBody& body, Program& program) const = 0;
};

// Every registered law, ordered by id.
std::vector<const Law*> law_catalogue();
const Law& find_law(const std::string& id_or_equations);
bool register_law(const Law* law);

}  // namespace etalon::symbolic
