#include "etalon/runtime/flight/baseline.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <stdexcept>

namespace etalon {

// Defined by the list the build makes of runtime/flight/baselines/ (runtime/CMakeLists.txt): it
// references every baseline file's anchor, so linking the registry links every registration.
void link_registered_baselines();

namespace {

struct Registered {
  std::unique_ptr<Baseline> baseline;
  std::string file;
};

std::vector<Registered>& registry() {
  static std::vector<Registered> entries;
  return entries;
}

std::vector<const Baseline*> checked_registry() {
  link_registered_baselines();
  std::vector<const Baseline*> out;
  std::map<std::string, std::string> seen;  // id -> file
  for (const Registered& r : registry()) {
    const std::string& id = r.baseline->id();
    const std::string stem = std::filesystem::path(r.file).stem().string();
    if (stem != id)
      throw std::logic_error("baseline " + id + " is defined in " + r.file + " (name the file " + id + ".cpp)");
    if (const auto it = seen.find(id); it != seen.end())
      throw std::logic_error("two baselines with id " + id + ": " + it->second + " and " + r.file);
    seen[id] = r.file;
    out.push_back(r.baseline.get());
  }
  std::sort(out.begin(), out.end(), [](const Baseline* a, const Baseline* b) {
    return a->rank() != b->rank() ? a->rank() < b->rank() : a->id() < b->id();
  });
  return out;
}

}  // namespace

double Baseline::sign_margin(const Eigen::Quaterniond& nu, int sign, double /*hysteresis*/) const {
  return sign * nu.w() + 0.0;
}

Eigen::Vector3d mrp_on_branch(const Eigen::Quaterniond& nu, int sign) {
  return sign == -1 ? (-nu.vec() / (1 - nu.w())).eval() : (nu.vec() / (1 + nu.w())).eval();
}

int mrp_sign(const Eigen::Quaterniond& nu) {
  const Eigen::Vector3d sigma = nu.vec() / (1 + nu.w());
  return !(1 + nu.w() > 0) || sigma.squaredNorm() > 1 ? -1 : 1;
}

Eigen::Vector3d j_scaled_torque(const BaselineErrors& e, const Eigen::Vector3d& u, const Eigen::Matrix3d& J) {
  return (J * (e.omega_r_dot - u) + e.omega_x.cross(J * e.omega_x) - e.M).eval();
}

const std::vector<const Baseline*>& baselines() {
  static const std::vector<const Baseline*> sorted = checked_registry();
  return sorted;
}

const Baseline* find_baseline(const std::string& id) {
  for (const Baseline* b : baselines())
    if (b->id() == id) return b;
  return nullptr;
}

const Baseline& baseline(const std::string& id) {
  if (const Baseline* b = find_baseline(id)) return *b;
  throw std::invalid_argument("unknown baseline '" + id + "' (there are " + baseline_names() + ")");
}

std::vector<std::string> baseline_ids() {
  std::vector<std::string> ids;
  for (const Baseline* b : baselines()) ids.push_back(b->id());
  return ids;
}

std::string baseline_names() {
  std::string names;
  for (const Baseline* b : baselines()) names += (names.empty() ? "" : ", ") + b->id();
  return names;
}

std::string baseline_source_file(const Baseline& b) {
  for (const Registered& r : registry())
    if (r.baseline.get() == &b) return r.file;
  return b.id() + ".cpp";
}

bool register_baseline(std::unique_ptr<Baseline> b, const char* id, int rank, const char* source_file) {
  b->id_ = id;
  b->rank_ = rank;
  registry().push_back({std::move(b), source_file});
  return true;
}

}  // namespace etalon
