#pragma once
// A control law as the paper prints it, in structured form. Adding a law is one file in laws/ that
// implements this interface and ends with ETALON_REGISTER_LAW; its id, shape, reference form, gains
// and states reach every stage (prover, errata, generator, generated catalogue, runtime, Simbody)
// from here.
#include "symbolic/law_shape.hpp"
#include "symbolic/reference_form.hpp"
#include "symbolic/straight_line_program.hpp"

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace etalon::symbolic {

// The step symbols of a law's outputs; a law's initializer may stop before the members with defaults.
struct LawOutputs {
  Quat nu_star;                   // the law's ν* = λ̄°∘λ step
  Vec3 rate_error;                // its rate error in body axes: δω_X (δ) or Δω_X (Δ)
  Vec3 stabilizing;               // δε_X or Δε_X, the stabilizing acceleration
  Vec3 eps_x;                     // ε_X, the required absolute angular acceleration
  Vec3 torque;                    // U_X
  std::vector<ex> state_rates{};  // ṡ, ω̇0 for the regular laws; empty without states
  // δ laws that work in inertial axes may name their ν = λ∘λ̄° and δω_ξ = λ∘δω_X∘λ̄ steps too;
  // the prover checks them against their definitions and reads them as the error coordinates.
  std::optional<Quat> nu = std::nullopt;
  std::optional<Vec3> rate_error_xi = std::nullopt;
  // A law printed as a control u and (2.5)/(2.6) may name its u step (δu_ξ or Δu_X): the prover
  // checks the stabilizing acceleration against (2.5)/(2.6) of it and closes the loop on u directly.
  std::optional<Vec3> control = std::nullopt;
};

// Another print of a law, for the errata: the paper prints some laws more than once (both sides of
// the "=" in (2.11)-(2.14), the four-dimensional (2.15)-(2.20), the splits (2.22)-(2.27), the
// onboard (5.13)-(5.16)). `build` gives the print's stabilizing acceleration; `build_4d` instead a
// four-dimensional print as the four-dimensional stabilizing acceleration E_X (scalar part ω̇0,
// vector part δε_X or Δε_X), the print's own conversion included (the 4-D (2.5)/(2.6) for a printed
// control δU_ξ, ΔU_X). Both define their steps after the law's own and may read them through `out`.
// A print that uses symbols Part 2 does not define (C(v), S(Θ) of Part 1) lists them in `missing`,
// is reported "not self-contained" and has no build. Members with defaults may be left out.
struct Print {
  using Build3 = std::function<Vec3(const ControlledBody&, Program&, const LawOutputs& out)>;
  using Build4 = std::function<Quat(const ControlledBody&, Program&, const LawOutputs& out)>;
  std::string equation;                 // e.g. "(2.11), right of the =" or "(5.13)"
  std::vector<std::string> missing{};   // e.g. {"C(v)"}
  Build3 build = nullptr;
  Build4 build_4d = nullptr;
  // For a 4-D print of two equations, the one of the scalar part (e.g. "(2.22)" of "(2.22)+(2.23)");
  // empty: the scalar part belongs to `equation`.
  std::string scalar_equation{};
  // How the transcription was read, e.g. "the bare omega0 = read as d(omega0)/dt =".
  std::string reading{};
  // A print that corrects another (an erratum's corrected formula): that print's equation label.
  std::string corrects{};
};

class Law {
 public:
  virtual ~Law() = default;
  // The printed equation numbers, e.g. "(5.7)-(5.12)" or "(2.1)+(2.5)": the law's one name.
  virtual std::string equations() const = 0;
  virtual std::string title() const = 0;
  virtual LawShape shape() const = 0;
  // The printed law as steps of `program` over the symbols of `body` (made for shape()).
  virtual LawOutputs build(const ControlledBody& body, Program& program) const = 0;

  // The law's other prints of its stabilizing acceleration (none by default).
  virtual std::vector<Print> prints() const { return {}; }
  // Readings of the transcription behind the law's own steps, by equation, e.g. {"(5.3)", "..."}.
  virtual std::vector<std::pair<std::string, std::string>> readings() const { return {}; }
  // A scalar-gain law that is a quaternion-gain law at p_v = q_v = 0 ((2.10)): that law's
  // equations; empty otherwise. Proved by special_case.hpp, so the scalar law needs no mathematics
  // of its own.
  virtual std::string special_case_of() const { return {}; }

  // "law_5_7_5_12": the equation numbers of equations(), the file and function name.
  std::string id() const;
  ReferenceForm reference_form() const { return ReferenceForm(shape().variable); }
};

// The numbers in an equations string, in order: "(5.7)-(5.12)" -> 5 7 5 12.
std::vector<int> equation_numbers(const std::string& equations);
// "law_" followed by equation_numbers joined by "_".
std::string law_id(const std::string& equations);

// Every registered law, ordered by its equation numbers taken as numbers. Throws std::logic_error
// when two laws share an id, a law's file is not named by its id, or a shape is not one the paper
// has (matrix gains belong to (1.1), (1.2); quaternion gains to (1.3), (1.4)).
std::vector<const Law*> law_catalogue();
// By id or equations; std::invalid_argument naming the key (and the laws there are) otherwise.
const Law& find_law(const std::string& id_or_equations);
bool register_law(std::unique_ptr<const Law> law, const std::string& source_file);
// The file a law was registered from (its __FILE__).
std::string law_source_file(const Law& law);

}  // namespace etalon::symbolic

// At namespace scope in a law's file (inside an anonymous namespace).
#define ETALON_REGISTER_LAW(LawClass) \
  const bool law_registered = ::etalon::symbolic::register_law(std::make_unique<LawClass>(), __FILE__)
