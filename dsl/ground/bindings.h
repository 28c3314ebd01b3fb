// The binding part of grounding (internal to the Grounder, dsl/ground/grounder.h): the
// instances and relation tuples, the bindings of a template's variables that satisfy
// its `where` condition, and the ground variables of each template by binding.
#pragma once

#include <cstddef>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

#include "dsl/ground/ground_model.h"
#include "dsl/ground/instances.h"
#include "dsl/semantic/model.h"

namespace loci::dsl {

// Bound variable -> instance name; both point into the model and the instance tables,
// which outlive a grounding run, so bindings copy no strings. A binding made by a
// quantifier also knows the instance list it ranges over and the instance's position
// there, so ground variables are found by index instead of by name.
struct Bound {
  const std::string* var;
  const std::string* name;
  const std::vector<std::string>* list = nullptr;
  std::size_t index = 0;  // *name == (*list)[index] when list is set
};
using Env = std::vector<Bound>;

// The innermost binding of `var` (nullptr when unbound); inline, as formulas read it
// for every atom argument of every binding.
inline const Bound* lookupBound(const Env& env, const std::string& var) {
  for (auto it = env.rbegin(); it != env.rend(); ++it)
    if (*it->var == var) return &*it;
  return nullptr;
}

inline const std::string* lookupEnv(const Env& env, const std::string& var) {
  const Bound* b = lookupBound(env, var);
  return b ? b->name : nullptr;
}

// A soft-evidence observation bound to the ground variable it is about.
struct BoundObservation {
  const EvidenceDecl* decl;
  VarId var;
  double p;
  std::string bindings;  // "x=A, y=B"
};

// "x=A, y=B", the bindings of a factor's provenance.
std::string describe(const Env& env);
// The name of a ground variable, like On(A,B).
std::string groundName(const std::string& name, const std::vector<std::string>& args);

class Bindings {
 public:
  // Reads the instances and relation tuples; throws loci::DataError naming the JSON
  // path for an unknown type, relation or instance, or a tuple of the wrong arity.
  Bindings(const Model& m, const Instances& in);

  // Calls fn for every binding of `binders` (extending env) that satisfies `cond`.
  void forEachBinding(const std::vector<Binder>& binders, Env& env, const Formula* cond,
                      const std::function<void()>& fn) const;
  // The truth of a `where` condition (relations and instance comparisons) under env.
  bool condition(const Formula& f, Env& env) const;
  // Whether an atom names a relation (known per atom after its first use).
  bool isRelation(const Atom& a) const;

  // Adds one ground variable of template v to g per binding that satisfies its
  // condition; returns how many.
  std::size_t addVariables(const VarDecl& v, GroundModel& g);
  // The ground variable of a template atom under env (nullopt: the template's
  // condition excludes it).
  std::optional<VarId> atomVar(const Atom& a, const Env& env) const;
  // atomVar, or a GroundingError saying `decl` cannot be grounded for env.
  VarId requireVar(const Atom& atom, const Env& env, const std::string& decl) const;
  // The observations of `in`, each bound to its ground variable (after addVariables);
  // throws loci::DataError naming the JSON path for an unknown template or instance, a
  // wrong arity, a variable the condition excludes, or p outside [0, 1].
  std::vector<BoundObservation> observations(const Instances& in) const;

 private:
  // Per template: its variables by instance positions, first parameter fastest
  // (kNoVar: excluded by the condition); ids empty when the table would be too large.
  struct VarTable {
    std::vector<const std::vector<std::string>*> lists;
    std::vector<std::size_t> strides;
    std::vector<VarId> ids;
  };
  static constexpr VarId kNoVar = std::numeric_limits<VarId>::max();
  static constexpr double kMaxDenseTable = double(std::size_t{1} << 22);

  [[noreturn]] void fail(const SourcePos& pos, const std::string& msg) const;
  // Throws loci::DataError at `path` unless `name` is an instance of `type`.
  void checkInstance(const std::string& name, const std::string& type, const std::string& path) const;
  const std::vector<std::string>& instancesOf(const std::string& type) const;
  // The ground variable of template `tmpl` at instances `a` (nullopt: excluded by the
  // template's condition).
  std::optional<VarId> groundVar(const std::string& tmpl, const std::vector<std::string>& a) const;
  // The instances bound to an atom's arguments.
  std::vector<std::string> args(const Atom& a, const Env& env) const;
  std::optional<VarId> groundVarByKey(const std::string& tmpl, const std::string& k) const;
  std::string atomKey(const Atom& a, const Env& env) const;

  const Model& m_;
  std::map<std::string, std::string> typeOf_;
  std::map<std::string, std::vector<std::string>> inst_;
  std::map<std::string, std::set<std::vector<std::string>>> rels_;
  std::map<std::string, std::unordered_map<std::string, VarId>> vars_;  // template -> key -> id
  std::map<std::string, VarTable> tables_;
  mutable std::unordered_map<const Atom*, const VarTable*> atomTable_;
  mutable std::unordered_map<const Atom*, bool> atomIsRelation_;
};

}  // namespace loci::dsl
