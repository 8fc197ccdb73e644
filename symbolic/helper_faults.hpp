#pragma once
// Deliberate faults in the helpers every stage shares, for the tests that show `etalon verify`
// rejects a mistake made the same way on both sides of a proof — in the law and in the form or the
// coordinates it is proved in — where it would cancel. None is in force outside those tests.
#include "symbolic/quaternion.hpp"

#include <functional>
#include <utility>

namespace etalon::symbolic {

class ControlledBody;

struct HelperFaults {
  // Replaces cross(a, b) everywhere (must not call cross).
  std::function<Vec3(const Vec3& a, const Vec3& b)> cross;
  // Replaces matrix_gain_times(diagonal, skew, sign, x) everywhere.
  std::function<Vec3(const Vec3& diagonal, const Vec3& skew, int sign, const Vec3& x)> matrix_gain_times;
  // Alters each ErrorCoordinates' map from body to error coordinates once it is made.
  std::function<void(GiNaC::exmap& to_error, const ControlledBody& body)> to_error;
};

// The faults in force; nullptr when none.
const HelperFaults* helper_faults();

// Puts `faults` in force for its lifetime (one thread; the previous faults come back after).
class ScopedHelperFaults {
 public:
  explicit ScopedHelperFaults(HelperFaults faults);
  ~ScopedHelperFaults();
  ScopedHelperFaults(const ScopedHelperFaults&) = delete;
  ScopedHelperFaults& operator=(const ScopedHelperFaults&) = delete;

 private:
  HelperFaults faults_;
  const HelperFaults* previous_;
};

}  // namespace etalon::symbolic
