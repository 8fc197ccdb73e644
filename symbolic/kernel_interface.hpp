#pragma once
// The one description of a generated kernel's arguments. ControlledBody makes its symbols from it,
// the generator prints generated/law_interface.hpp (the argument structs, documented) and every
// kernel's signature from it, so the order and meaning of an argument are stated once.
#include "symbolic/law_shape.hpp"

#include <string>
#include <vector>

namespace etalon::symbolic {

struct KernelField {
  std::string name;                  // C member name, e.g. "lambda_p"
  std::string doc;                   // printed beside the member
  std::vector<std::string> symbols;  // GiNaC symbol name per component; one component: a scalar
};

struct KernelStruct {
  std::string type;       // C type, e.g. "LawInputs"
  std::string parameter;  // its parameter in the kernel, e.g. "in"
  std::string doc;
  std::vector<KernelField> fields;
  int size() const;       // number of doubles
};

// The instant at which a law is evaluated: body, program and model (parameter `in`).
const KernelStruct& instant_inputs();
// The gains of a structure (parameter `gains`).
const KernelStruct& gain_inputs(GainStructure gains);
// The controller states (parameter `states`); nullptr when the law has none.
const KernelStruct* state_inputs(ControllerStates states);
// What every law kernel writes (parameter `out`): eps_x, torque, state_rate.
const KernelStruct& law_outputs();
// What every error kernel writes (parameter `out`): the form's variable x and its rate.
const KernelStruct& error_outputs();

// How generated code names component i of a field: "in.lambda[0]", "gains.p0", "out->eps_x[1]".
std::string c_component(const KernelStruct& s, const KernelField& f, int i);
const KernelField& field(const KernelStruct& s, const std::string& name);

}  // namespace etalon::symbolic
