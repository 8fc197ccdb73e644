#include "symbolic/helper_faults.hpp"

namespace etalon::symbolic {
namespace {
const HelperFaults* in_force = nullptr;
}  // namespace

const HelperFaults* helper_faults() { return in_force; }

ScopedHelperFaults::ScopedHelperFaults(HelperFaults faults)
    : faults_(std::move(faults)), previous_(in_force) {
  in_force = &faults_;
}

ScopedHelperFaults::~ScopedHelperFaults() { in_force = previous_; }

}  // namespace etalon::symbolic
