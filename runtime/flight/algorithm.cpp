#include "runtime/flight/algorithm.hpp"

namespace etalon {

const char* equations(Algorithm algorithm) {
  switch (algorithm) {
    case Algorithm::delta_5_1_5_6: return "(5.1)-(5.6)";
    case Algorithm::Delta_5_7_5_12: return "(5.7)-(5.12)";
  }
  return "unknown";
}

const char* reference_form(Algorithm algorithm) {
  switch (algorithm) {
    case Algorithm::delta_5_1_5_6: return "(1.3)";
    case Algorithm::Delta_5_7_5_12: return "(1.4)";
  }
  return "unknown";
}

}  // namespace etalon
