#include "dsl/ground/propositional.h"

namespace loci::dsl {

Prop Prop::negation(Prop a) {
  if (a.kind == Kind::Const) return constant(!a.value);
  if (a.kind == Kind::Not) return std::move(a.kids[0]);
  Prop p;
  p.kind = Kind::Not;
  p.kids.push_back(std::move(a));
  return p;
}

namespace {

// And (absorbing = false) or Or (absorbing = true).
Prop junction(Prop::Kind kind, std::vector<Prop> kids, bool absorbing) {
  Prop p;
  p.kind = kind;
  bool plain = kids.size() >= 2;  // nothing to fold or flatten: keep the vector
  for (const auto& k : kids) plain = plain && k.kind != Prop::Kind::Const && k.kind != kind;
  if (plain) {
    p.kids = std::move(kids);
    return p;
  }
  p.kids.reserve(kids.size());
  for (auto& k : kids) {
    if (k.kind == Prop::Kind::Const) {
      if (k.value == absorbing) return Prop::constant(absorbing);
      continue;
    }
    if (k.kind == kind) {
      for (auto& g : k.kids) p.kids.push_back(std::move(g));
    } else {
      p.kids.push_back(std::move(k));
    }
  }
  if (p.kids.empty()) return Prop::constant(!absorbing);
  if (p.kids.size() == 1) return std::move(p.kids[0]);
  return p;
}

}  // namespace

Prop Prop::conjunction(std::vector<Prop> kids) { return junction(Kind::And, std::move(kids), false); }
Prop Prop::disjunction(std::vector<Prop> kids) { return junction(Kind::Or, std::move(kids), true); }

Prop Prop::equivalence(Prop a, Prop b) {
  if (a.kind == Kind::Const) return a.value ? b : negation(std::move(b));
  if (b.kind == Kind::Const) return b.value ? a : negation(std::move(a));
  Prop p;
  p.kind = Kind::Iff;
  p.kids.push_back(std::move(a));
  p.kids.push_back(std::move(b));
  return p;
}

void Prop::collectVars(std::set<VarId>& out) const {
  if (kind == Kind::Lit) out.insert(var);
  for (const auto& k : kids) k.collectVars(out);
}

bool Prop::eval(const std::vector<std::size_t>& a) const {
  switch (kind) {
    case Kind::Const: return value;
    case Kind::Lit: return a[var] == state;
    case Kind::Not: return !kids[0].eval(a);
    case Kind::And:
      for (const auto& k : kids)
        if (!k.eval(a)) return false;
      return true;
    case Kind::Or:
      for (const auto& k : kids)
        if (k.eval(a)) return true;
      return false;
    case Kind::Iff: return kids[0].eval(a) == kids[1].eval(a);
  }
  return false;
}

}  // namespace loci::dsl
