#include "dsl/formula_compiler.h"

#include <algorithm>
#include <map>
#include <optional>
#include <set>

#include "engine/error.h"

namespace loci::dsl {

namespace {

// A copy of f whose literals index positions in `local` instead of VarIds, so a table
// is evaluated on an assignment of its own few variables.
Prop localised(const Prop& f, const std::vector<VarId>& local) {
  Prop p = f;
  if (p.kind == Prop::Kind::Lit)
    p.var = static_cast<VarId>(std::lower_bound(local.begin(), local.end(), p.var) - local.begin());
  for (auto& k : p.kids) k = localised(k, local);
  return p;
}

}  // namespace

Factor FormulaCompiler::table(const Prop& f, double whenTrue, double whenFalse) const {
  const auto varSet = f.vars();
  std::vector<VarId> vars(varSet.begin(), varSet.end());  // sorted
  std::vector<std::size_t> cards;
  for (VarId v : vars) cards.push_back(card_(v));
  const std::size_t n = tableSize(cards);
  const Prop g = localised(f, vars);
  std::vector<double> values(n);
  std::vector<std::size_t> idx(vars.size(), 0);
  for (std::size_t i = 0; i < n; ++i) {
    values[i] = g.eval(idx) ? whenTrue : whenFalse;
    for (std::size_t k = 0; k < vars.size(); ++k) {  // first variable fastest
      if (++idx[k] < cards[k]) break;
      idx[k] = 0;
    }
  }
  return Factor(vars, cards, values);
}

Prop FormulaCompiler::auxFor(Prop f) {
  if (f.kind == Prop::Kind::Lit && card_(f.var) == 2 && f.state == 1) return f;
  f = reduce(std::move(f));
  const VarId a = newAux_();
  Prop eq = Prop::equivalence(Prop::literal(a, 1), f);
  emitAux_(table(eq, 1.0, 0.0));
  return Prop::literal(a, 1);
}

Prop FormulaCompiler::chain(Prop f) {
  const Prop::Kind kind = f.kind;
  auto make = [kind](std::vector<Prop> kids) {
    return kind == Prop::Kind::And ? Prop::conjunction(std::move(kids)) : Prop::disjunction(std::move(kids));
  };
  const std::size_t budget = params_.maxVars - 1;  // one slot for the running auxiliary
  std::vector<Prop> group;
  std::set<VarId> groupVars;
  std::optional<Prop> acc;
  for (auto& k : f.kids) {
    Prop kid = reduce(std::move(k));
    if (kid.vars().size() > budget) kid = auxFor(std::move(kid));
    std::set<VarId> merged = groupVars;
    kid.collectVars(merged);
    if (merged.size() > budget && !group.empty()) {
      std::vector<Prop> kids;
      if (acc) kids.push_back(*acc);
      for (auto& g : group) kids.push_back(std::move(g));
      acc = auxFor(make(std::move(kids)));
      group.clear();
      groupVars.clear();
      merged.clear();
      kid.collectVars(merged);
    }
    group.push_back(std::move(kid));
    groupVars = std::move(merged);
  }
  std::vector<Prop> kids;
  if (acc) kids.push_back(*acc);
  for (auto& g : group) kids.push_back(std::move(g));
  return make(std::move(kids));
}

Prop FormulaCompiler::reduce(Prop f) {
  LOCI_REQUIRE(params_.maxVars >= 3, "formula compiler: maxVars must be at least 3");
  if (f.vars().size() <= params_.maxVars) return f;
  switch (f.kind) {
    case Prop::Kind::Not: return Prop::negation(reduce(std::move(f.kids[0])));
    case Prop::Kind::And:
    case Prop::Kind::Or: return chain(std::move(f));
    case Prop::Kind::Iff: {
      Prop a = auxFor(std::move(f.kids[0]));
      Prop b = auxFor(std::move(f.kids[1]));
      return Prop::equivalence(std::move(a), std::move(b));
    }
    default: return f;
  }
}

}  // namespace loci::dsl
