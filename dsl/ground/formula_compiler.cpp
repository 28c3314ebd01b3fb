#include "dsl/ground/formula_compiler.h"

#include <algorithm>
#include <cstdint>
#include <map>
#include <optional>
#include <set>

#include "engine/base/error.h"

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

void collect(const Prop& f, std::vector<VarId>& out) {
  if (f.kind == Prop::Kind::Lit) out.push_back(f.var);
  for (const auto& k : f.kids) collect(k, out);
}

// The variables of f, sorted, without a std::set.
std::vector<VarId> sortedVars(const Prop& f) {
  std::vector<VarId> v;
  collect(f, v);
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

std::size_t literalCount(const Prop& f) {
  std::size_t n = f.kind == Prop::Kind::Lit ? 1 : 0;
  for (const auto& k : f.kids) n += literalCount(k);
  return n;
}

// Tables over binary variables only, up to 2^kMaxBitVars entries, are evaluated 64
// entries at a time: entry i has bit p of i as the state of local variable p (first
// variable fastest), so a literal is a fixed bit pattern and the connectives are
// bitwise operations.
constexpr std::size_t kMaxBitVars = 12;
constexpr std::size_t kMaxWords = (std::size_t{1} << kMaxBitVars) / 64;

std::uint64_t literalWord(std::size_t p, std::size_t w) {
  static constexpr std::uint64_t pattern[6] = {0xAAAAAAAAAAAAAAAAull, 0xCCCCCCCCCCCCCCCCull, 0xF0F0F0F0F0F0F0F0ull,
                                               0xFF00FF00FF00FF00ull, 0xFFFF0000FFFF0000ull, 0xFFFFFFFF00000000ull};
  if (p < 6) return pattern[p];
  return ((w >> (p - 6)) & 1) ? ~std::uint64_t{0} : 0;
}

void evalBits(const Prop& f, const std::vector<VarId>& vars, std::size_t words, std::uint64_t* out) {
  switch (f.kind) {
    case Prop::Kind::Const:
      for (std::size_t w = 0; w < words; ++w) out[w] = f.value ? ~std::uint64_t{0} : 0;
      return;
    case Prop::Kind::Lit: {
      const auto p = static_cast<std::size_t>(std::lower_bound(vars.begin(), vars.end(), f.var) - vars.begin());
      for (std::size_t w = 0; w < words; ++w) {
        const std::uint64_t one = literalWord(p, w);
        out[w] = f.state == 1 ? one : f.state == 0 ? ~one : 0;
      }
      return;
    }
    case Prop::Kind::Not:
      evalBits(f.kids[0], vars, words, out);
      for (std::size_t w = 0; w < words; ++w) out[w] = ~out[w];
      return;
    case Prop::Kind::And:
    case Prop::Kind::Or:
    case Prop::Kind::Iff: {
      evalBits(f.kids[0], vars, words, out);
      std::uint64_t tmp[kMaxWords];
      for (std::size_t k = 1; k < f.kids.size(); ++k) {
        evalBits(f.kids[k], vars, words, tmp);
        for (std::size_t w = 0; w < words; ++w)
          out[w] = f.kind == Prop::Kind::And ? (out[w] & tmp[w])
                   : f.kind == Prop::Kind::Or ? (out[w] | tmp[w])
                                              : ~(out[w] ^ tmp[w]);
      }
      return;
    }
  }
}

}  // namespace

Factor FormulaCompiler::table(const Prop& f, double whenTrue, double whenFalse) const {
  std::vector<VarId> vars = sortedVars(f);
  std::vector<std::size_t> cards;
  cards.reserve(vars.size());
  bool binary = vars.size() <= kMaxBitVars;
  for (VarId v : vars) {
    cards.push_back(card_(v));
    binary = binary && cards.back() == 2;
  }
  const std::size_t n = tableSize(cards);
  std::vector<double> values(n);
  if (binary) {
    std::uint64_t bits[kMaxWords];
    evalBits(f, vars, (n + 63) / 64, bits);
    for (std::size_t i = 0; i < n; ++i) values[i] = ((bits[i >> 6] >> (i & 63)) & 1) ? whenTrue : whenFalse;
  } else {
    const Prop g = localised(f, vars);
    std::vector<std::size_t> idx(vars.size(), 0);
    for (std::size_t i = 0; i < n; ++i) {
      values[i] = g.eval(idx) ? whenTrue : whenFalse;
      for (std::size_t k = 0; k < vars.size(); ++k) {  // first variable fastest
        if (++idx[k] < cards[k]) break;
        idx[k] = 0;
      }
    }
  }
  return Factor(std::move(vars), std::move(cards), std::move(values));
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
    if (literalCount(kid) > budget && sortedVars(kid).size() > budget) kid = auxFor(std::move(kid));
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
  // At most maxVars literals: at most maxVars variables, no set needed.
  if (literalCount(f) <= params_.maxVars || sortedVars(f).size() <= params_.maxVars) return f;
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
