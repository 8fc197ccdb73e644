#pragma once
// A law in its structured form: a straight-line program of named steps, each defining fresh symbols
// from the model's inputs and earlier steps. The same program is flattened for the proofs and emitted,
// step by step, as generated C++ — so the code that flies is the form that was proved.
#include "symbolic/controlled_body.hpp"

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace etalon::symbolic {

struct Step {
  std::string name;                 // e.g. "Delta_omega"
  std::string equation;             // the paper's equation it implements, e.g. "(5.8)"
  std::vector<GiNaC::symbol> lhs;   // one symbol per component
  std::vector<ex> rhs;              // in inputs and earlier lhs symbols
};

// A deliberate change to one step, applied as the step is defined (a wrong law the prover must reject).
struct Mutation {
  std::string step;
  std::string description;
  std::function<std::vector<ex>(const std::vector<ex>& rhs, const class Program& program,
                                const ControlledBody& body)>
      apply;
};

class Program {
 public:
  Program() = default;
  // A program whose steps are altered by `mutations`, which may refer to the symbols of `body`.
  Program(std::vector<Mutation> mutations, const ControlledBody& body)
      : mutations_(std::move(mutations)), body_(&body) {}

  ex define(const std::string& name, const std::string& equation, const ex& value);
  Vec3 define(const std::string& name, const std::string& equation, const Vec3& value);
  Quat define(const std::string& name, const std::string& equation, const Quat& value);

  const std::vector<Step>& steps() const { return steps_; }
  const Step& step(const std::string& name) const;
  Vec3 vec(const std::string& name) const;   // the lhs symbols of a 3-component step

  // Every step symbol replaced by its value in the inputs alone, except the symbols in `keep`.
  ex flatten(const ex& e) const;
  ex flatten_except(const ex& e, const GiNaC::lst& keep) const;
  // Mutations whose step never occurred (a misspelt mutant must not pass silently as "rejected").
  std::vector<std::string> unused_mutations() const;

 private:
  std::vector<ex> define_components(const std::string& name, const std::string& equation,
                                    std::vector<ex> rhs);
  std::vector<Step> steps_;
  std::vector<Mutation> mutations_;
  std::vector<bool> used_;
  const ControlledBody* body_ = nullptr;
  GiNaC::exmap flat_;   // lhs symbol -> value in inputs
};

}  // namespace etalon::symbolic
