#include "symbolic/kernel_interface.hpp"

#include <stdexcept>

namespace etalon::symbolic {

namespace {

std::vector<std::string> numbered(const std::string& stem, int first, int count) {
  std::vector<std::string> out;
  for (int i = 0; i < count; ++i) out.push_back(stem + std::to_string(first + i));
  return out;
}

}  // namespace

int KernelStruct::size() const {
  int n = 0;
  for (const auto& f : fields) n += static_cast<int>(f.symbols.size());
  return n;
}

const KernelStruct& instant_inputs() {
  static const KernelStruct s{
      "LawInputs", "in", "The body, the program and the model at one instant.",
      {{"lambda", "λ: body attitude in ξ, scalar first, unit", numbered("lambda", 0, 4)},
       {"omega_x", "ω_X: body rate, body axes, rad/s", numbered("omega", 1, 3)},
       {"lambda_p", "λ°: program attitude in ξ, scalar first, unit", numbered("lambdap", 0, 4)},
       {"omega_z", "ω_Z°: program rate, program axes, rad/s", numbered("omegaz", 1, 3)},
       {"eps_z", "ε_Z° = dω_Z°/dt, program axes, rad/s²", numbered("epsz", 1, 3)},
       {"J", "inertia tensor, body axes: J11 J22 J33 J12 J13 J23", {"J11", "J22", "J33", "J12", "J13", "J23"}},
       {"M", "M_X: external torque the law compensates, body axes", numbered("M", 1, 3)}}};
  return s;
}

const KernelStruct& gain_inputs(GainStructure gains) {
  static const KernelStruct scalar{
      "ScalarGainInputs", "gains", "Scalar gains p0, q0 > 0 (the special case (2.10)).",
      {{"p0", "p0: rate gain", {"p0"}}, {"q0", "q0: position gain", {"q0"}}}};
  static const KernelStruct matrix{
      "MatrixGainInputs", "gains",
      "Matrix gains P0 = diag(p0) plus K(p_v), Q0 = diag(q0) plus K(q_v) of (1.1), (1.2).",
      {{"p0", "diagonal of P0, > 0", numbered("P0", 1, 3)},
       {"p_v", "p_v of the skew part K(p_v)", numbered("pv", 1, 3)},
       {"q0", "diagonal of Q0, > 0", numbered("Q0", 1, 3)},
       {"q_v", "q_v of the skew part K(q_v)", numbered("qv", 1, 3)}}};
  static const KernelStruct quaternion{
      "QuaternionGainInputs", "gains", "Quaternion gains p = p0 + p_v, q = q0 + q_v of (1.3), (1.4).",
      {{"p", "p, scalar first", numbered("p", 0, 4)}, {"q", "q, scalar first", numbered("q", 0, 4)}}};
  switch (gains) {
    case GainStructure::scalar: return scalar;
    case GainStructure::matrix: return matrix;
    case GainStructure::quaternion: return quaternion;
  }
  throw std::logic_error("unknown gain structure");
}

const KernelStruct* state_inputs(ControllerStates states) {
  static const KernelStruct s_omega0{
      "RegularStates", "states", "The regular laws' controller states (sec. 5: s(0) = 1, ω0(0) = 0).",
      {{"s", "s = |N*|⁻¹ (2.28), > 0", {"s"}}, {"omega0", "ω0, scalar part of Ω_X = ω0 + ω_X", {"omega0"}}}};
  return states == ControllerStates::s_omega0 ? &s_omega0 : nullptr;
}

const KernelStruct& law_outputs() {
  static const KernelStruct s{
      "LawOutputs", "out", "What a law kernel writes.",
      {{"eps_x", "ε_X: required absolute angular acceleration, body axes", numbered("eps_x", 0, 3)},
       {"torque", "U_X = J ε_X + ω_X × J ω_X − M_X (2.9), body axes", numbered("torque", 0, 3)},
       {"state_rate", "rates of the controller states in RegularStates order (ṡ, ω̇0); unused "
                      "without states", numbered("state_rate", 0, 2)}}};
  return s;
}

const KernelStruct& error_outputs() {
  static const KernelStruct s{
      "ErrorOutputs", "out",
      "The reference form's homogeneous variable x and its rate: μ = N − 1 or N* − 1 (4 "
      "components) for (1.3), (1.4); y or z (first 3 components) for (1.1), (1.2).",
      {{"x", "x", numbered("x", 0, 4)}, {"x_dot", "dx/dt", numbered("x_dot", 0, 4)}}};
  return s;
}

std::string c_component(const KernelStruct& s, const KernelField& f, int i) {
  const std::string access = s.parameter == "out" ? "->" : ".";
  std::string c = s.parameter + access + f.name;
  if (f.symbols.size() > 1) c += "[" + std::to_string(i) + "]";
  return c;
}

const KernelField& field(const KernelStruct& s, const std::string& name) {
  for (const auto& f : s.fields)
    if (f.name == name) return f;
  throw std::logic_error(s.type + " has no field " + name);
}

}  // namespace etalon::symbolic
