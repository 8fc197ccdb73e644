#include "symbolic/straight_line_program.hpp"

#include <stdexcept>

namespace etalon::symbolic {

std::vector<ex> Program::define_components(const std::string& name, const std::string& equation,
                                           std::vector<ex> rhs) {
  for (const auto& s : steps_)
    if (s.name == name) throw std::logic_error("step defined twice: " + name);
  used_.resize(mutations_.size(), false);
  for (std::size_t m = 0; m < mutations_.size(); ++m) {
    if (mutations_[m].step != name) continue;
    rhs = mutations_[m].apply(rhs, *this, *body_);
    used_[m] = true;
  }
  Step step{name, equation, {}, rhs};
  std::vector<ex> out;
  for (std::size_t i = 0; i < rhs.size(); ++i) {
    const std::string sym = rhs.size() == 1 ? name : name + "_" + std::to_string(i);
    step.lhs.emplace_back(sym);
    flat_[step.lhs.back()] = rhs[i].subs(flat_);
    out.push_back(step.lhs.back());
  }
  steps_.push_back(std::move(step));
  return out;
}

ex Program::define(const std::string& name, const std::string& equation, const ex& value) {
  return define_components(name, equation, {value})[0];
}
Vec3 Program::define(const std::string& name, const std::string& equation, const Vec3& value) {
  auto c = define_components(name, equation, {value[0], value[1], value[2]});
  return {{c[0], c[1], c[2]}};
}
Quat Program::define(const std::string& name, const std::string& equation, const Quat& value) {
  auto c = define_components(name, equation, {value[0], value[1], value[2], value[3]});
  return {c[0], {{c[1], c[2], c[3]}}};
}

const Step& Program::step(const std::string& name) const {
  for (const auto& s : steps_)
    if (s.name == name) return s;
  throw std::out_of_range("no step named " + name);
}

Vec3 Program::vec(const std::string& name) const {
  const Step& s = step(name);
  if (s.lhs.size() != 3) throw std::logic_error("step " + name + " is not a 3-vector");
  return {{s.lhs[0], s.lhs[1], s.lhs[2]}};
}

ex Program::flatten(const ex& e) const { return e.subs(flat_); }

ex Program::flatten_except(const ex& e, const GiNaC::lst& keep) const {
  // Flatten step by step so that later steps keep referring to the kept symbols.
  GiNaC::exmap m;
  for (const auto& s : steps_)
    for (std::size_t i = 0; i < s.lhs.size(); ++i) {
      bool kept = false;
      for (const auto& k : keep) kept = kept || k.is_equal(s.lhs[i]);
      if (!kept) m[s.lhs[i]] = s.rhs[i].subs(m);
    }
  return e.subs(m);
}

std::vector<std::string> Program::unused_mutations() const {
  std::vector<std::string> out;
  for (std::size_t m = 0; m < mutations_.size(); ++m)
    if (m >= used_.size() || !used_[m]) out.push_back(mutations_[m].step);
  return out;
}

}  // namespace etalon::symbolic
