// FormulaCompiler on seeded random propositional formulas: every table entry equals
// Prop::eval on the corresponding assignment (binary scopes take the bit-parallel
// path, scopes with a ternary variable the entry-wise one), and reduce() with
// auxiliaries keeps the formula's models: summing the auxiliaries out of the product
// of the emitted tables gives back the direct table.
#include "dsl/ground/formula_compiler.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace loci::dsl {
namespace {

Prop randomProp(std::mt19937_64& rng, const std::vector<std::size_t>& cards, int depth) {
  std::uniform_int_distribution<int> kind(0, depth <= 0 ? 0 : 5);
  std::uniform_int_distribution<std::size_t> var(0, cards.size() - 1);
  const int k = kind(rng);
  if (k == 0 || k == 5) {
    const auto v = static_cast<VarId>(var(rng));
    return Prop::literal(v, std::uniform_int_distribution<std::size_t>(0, cards[v] - 1)(rng));
  }
  if (k == 1) return Prop::negation(randomProp(rng, cards, depth - 1));
  if (k == 4) return Prop::equivalence(randomProp(rng, cards, depth - 1), randomProp(rng, cards, depth - 1));
  std::vector<Prop> kids;
  const int n = std::uniform_int_distribution<int>(2, 4)(rng);
  for (int i = 0; i < n; ++i) kids.push_back(randomProp(rng, cards, depth - 1));
  return k == 2 ? Prop::conjunction(std::move(kids)) : Prop::disjunction(std::move(kids));
}

TEST(FormulaCompiler, TableEntriesEqualDirectEvaluation) {
  for (std::uint64_t seed = 1; seed <= 200; ++seed) {
    std::mt19937_64 rng(seed);
    const std::size_t n = 3 + seed % 8;  // up to 10 variables: tables of up to 1024 entries
    std::vector<std::size_t> cards(n, 2);
    if (seed % 3 == 0) cards[seed % n] = 3;
    const Prop f = randomProp(rng, cards, 4);
    if (f.isConst()) continue;
    FormulaCompiler c({}, [] { return VarId{0}; }, [](Factor) {}, [&](VarId v) { return cards[v]; });
    const Factor t = c.table(f, 2.0, 0.5);
    const auto vars = f.vars();
    ASSERT_EQ(t.arity(), vars.size());
    std::vector<std::size_t> x(n, 0), local(t.arity(), 0);
    for (std::size_t i = 0; i < t.size(); ++i) {
      for (std::size_t k = 0; k < t.arity(); ++k) x[t.vars()[k]] = local[k];
      EXPECT_EQ(t[i], f.eval(x) ? 2.0 : 0.5) << "seed " << seed << " entry " << i;
      for (std::size_t k = 0; k < t.arity(); ++k) {
        if (++local[k] < t.cards()[k]) break;
        local[k] = 0;
      }
    }
  }
}

TEST(FormulaCompiler, AuxiliariesKeepTheModels) {
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    std::mt19937_64 rng(seed);
    const std::size_t n = 6 + seed % 4;
    std::vector<std::size_t> cards(n, 2);
    std::vector<Prop> kids;
    for (int i = 0; i < 4; ++i) kids.push_back(randomProp(rng, cards, 2));
    const Prop f = Prop::disjunction(std::move(kids));
    if (f.isConst()) continue;
    FormulaCompilerParams p;
    p.maxVars = 3;
    std::vector<Factor> emitted;
    FormulaCompiler c(
        p, [&] { cards.push_back(2); return static_cast<VarId>(cards.size() - 1); },
        [&](Factor a) { emitted.push_back(std::move(a)); }, [&](VarId v) { return cards[v]; });
    const Factor direct = c.table(f, 1.0, 0.0);
    const Prop r = c.reduce(f);
    Factor prod = c.table(r, 1.0, 0.0);
    for (const Factor& a : emitted) prod *= a;
    const Factor back = prod.sumMarginal(direct.vars());
    ASSERT_EQ(back.vars(), direct.vars()) << "seed " << seed;
    for (std::size_t i = 0; i < direct.size(); ++i) EXPECT_EQ(back[i], direct[i]) << "seed " << seed;
  }
}

}  // namespace
}  // namespace loci::dsl
