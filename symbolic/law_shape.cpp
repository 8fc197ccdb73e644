#include "symbolic/law_shape.hpp"

namespace etalon::symbolic {

std::string to_string(ErrorVariable v) {
  switch (v) {
    case ErrorVariable::nu_v: return "nu_v";
    case ErrorVariable::theta_xi: return "theta_xi";
    case ErrorVariable::nu_star_v: return "nu_star_v";
    case ErrorVariable::theta_x: return "theta_x";
    case ErrorVariable::N: return "N";
    case ErrorVariable::N_star: return "N_star";
  }
  return "?";
}

std::string to_string(GainStructure g) {
  switch (g) {
    case GainStructure::scalar: return "scalar";
    case GainStructure::matrix: return "matrix";
    case GainStructure::quaternion: return "quaternion";
  }
  return "?";
}

std::string to_string(ControllerStates s) {
  return s == ControllerStates::none ? "none" : "s_omega0";
}

std::string reference_form_number(ErrorVariable v) {
  switch (v) {
    case ErrorVariable::nu_v:
    case ErrorVariable::theta_xi: return "(1.1)";
    case ErrorVariable::nu_star_v:
    case ErrorVariable::theta_x: return "(1.2)";
    case ErrorVariable::N: return "(1.3)";
    case ErrorVariable::N_star: return "(1.4)";
  }
  return "?";
}

bool inertial_error(ErrorVariable v) {
  return v == ErrorVariable::nu_v || v == ErrorVariable::theta_xi || v == ErrorVariable::N;
}

int error_dimension(ErrorVariable v) {
  return v == ErrorVariable::N || v == ErrorVariable::N_star ? 4 : 3;
}

}  // namespace etalon::symbolic
