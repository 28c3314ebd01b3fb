// A ground (propositional) formula over factor-graph variables: the grounder turns a
// first-order formula plus a binding into one of these, folding atoms that do not
// exist to false and expanding quantifiers into n-ary and/or.
#pragma once

#include <cstddef>
#include <set>
#include <vector>

#include "engine/graph/variable.h"

namespace loci::dsl {

struct Prop {
  enum class Kind { Const, Lit, Not, And, Or, Iff };
  Kind kind = Kind::Const;
  bool value = true;      // Const
  VarId var = 0;          // Lit: var == state
  std::size_t state = 1;
  std::vector<Prop> kids;

  static Prop constant(bool v) { Prop p; p.value = v; return p; }
  static Prop literal(VarId v, std::size_t s) {
    Prop p;
    p.kind = Kind::Lit;
    p.var = v;
    p.state = s;
    return p;
  }
  // Simplifying constructors: constants fold, nested and/or flatten, !!a = a.
  static Prop negation(Prop a);
  static Prop conjunction(std::vector<Prop> kids);
  static Prop disjunction(std::vector<Prop> kids);
  static Prop equivalence(Prop a, Prop b);

  bool isConst() const { return kind == Kind::Const; }
  void collectVars(std::set<VarId>& out) const;
  std::set<VarId> vars() const {
    std::set<VarId> s;
    collectVars(s);
    return s;
  }
  // Truth value under a full assignment indexed by VarId.
  bool eval(const std::vector<std::size_t>& assignment) const;
};

}  // namespace loci::dsl
