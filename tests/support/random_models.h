// Seeded random factor graphs for cross-checking inference: chains, trees, trees of
// factors of any arity, grids and small dense graphs, with mixed cardinalities and
// optional hard zeros.
#pragma once

#include <algorithm>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "engine/graph/factor_graph.h"

namespace loci::testing {

struct RandomModelOptions {
  std::size_t minCard = 2;
  std::size_t maxCard = 3;
  double zeroProbability = 0.0;  // chance that an entry is a hard zero
  double logScale = 1.0;         // entries are exp(N(0, logScale))
  bool unaries = true;
};

class RandomModels {
 public:
  explicit RandomModels(std::uint64_t seed, RandomModelOptions o = {}) : rng_(seed), opt_(o) {}

  FactorGraph chain(std::size_t n) {
    FactorGraph g = variables(n);
    for (VarId i = 0; i + 1 < n; ++i) addFactor(g, {i, i + 1});
    addUnaries(g);
    return g;
  }
  FactorGraph tree(std::size_t n) {
    FactorGraph g = variables(n);
    for (VarId i = 1; i < n; ++i) addFactor(g, {static_cast<VarId>(uniform(0, i - 1)), i});
    addUnaries(g);
    return g;
  }
  FactorGraph grid(std::size_t rows, std::size_t cols) {
    FactorGraph g = variables(rows * cols);
    for (std::size_t r = 0; r < rows; ++r)
      for (std::size_t c = 0; c < cols; ++c) {
        const auto v = static_cast<VarId>(r * cols + c);
        if (c + 1 < cols) addFactor(g, {v, v + 1});
        if (r + 1 < rows) addFactor(g, {v, static_cast<VarId>(v + cols)});
      }
    addUnaries(g);
    return g;
  }
  // A tree of `factors` factors of arity `arity` (>= 2): each after the first shares one
  // variable of the ones before and brings arity - 1 new ones, so the variable-factor
  // graph has no cycle.
  FactorGraph factorTree(std::size_t factors, std::size_t arity) {
    FactorGraph g = variables(1 + factors * (arity - 1));
    VarId next = 1;
    for (std::size_t k = 0; k < factors; ++k) {
      std::vector<VarId> vars{static_cast<VarId>(uniform(0, next - 1))};
      for (std::size_t j = 1; j < arity; ++j) vars.push_back(next++);
      std::shuffle(vars.begin(), vars.end(), rng_);
      addFactor(g, vars);
    }
    addUnaries(g);
    return g;
  }
  // n variables, `factors` factors of arity 1..maxArity over random distinct variables.
  FactorGraph dense(std::size_t n, std::size_t factors, std::size_t maxArity) {
    FactorGraph g = variables(n);
    for (std::size_t k = 0; k < factors; ++k) {
      const std::size_t arity = uniform(1, std::min(maxArity, n));
      std::vector<VarId> all(n);
      for (VarId i = 0; i < n; ++i) all[i] = i;
      std::shuffle(all.begin(), all.end(), rng_);
      all.resize(arity);
      addFactor(g, all);
    }
    addUnaries(g);
    return g;
  }
  // A Bayesian network: n variables named "b0", "b1", ... with states "s0", "s1", ...,
  // a random topological order (so a child is not always the highest VarId), each
  // variable with up to maxParents parents before it in that order and a normalised
  // CPT (rows drawn like the other factors' entries, hard zeros included).
  FactorGraph bayesNet(std::size_t n, std::size_t maxParents) {
    FactorGraph g;
    for (std::size_t i = 0; i < n; ++i) {
      std::vector<std::string> states(uniform(opt_.minCard, opt_.maxCard));
      for (std::size_t s = 0; s < states.size(); ++s) states[s] = "s" + std::to_string(s);
      g.addVariable(Variable("b" + std::to_string(i), states));
    }
    std::vector<VarId> order(n);
    for (VarId i = 0; i < n; ++i) order[i] = i;
    std::shuffle(order.begin(), order.end(), rng_);
    for (std::size_t i = 0; i < n; ++i) {
      std::vector<VarId> before(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(i));
      std::shuffle(before.begin(), before.end(), rng_);
      before.resize(std::min(before.size(), uniform(0, maxParents)));
      std::vector<VarId> vars{order[i]};
      vars.insert(vars.end(), before.begin(), before.end());
      std::vector<std::size_t> cards;
      for (VarId v : vars) cards.push_back(g.variable(v).card());
      const std::size_t card = cards[0];
      std::size_t rows = 1;
      for (std::size_t k = 1; k < cards.size(); ++k) rows *= cards[k];
      std::normal_distribution<double> normal(0.0, opt_.logScale);
      std::bernoulli_distribution zero(opt_.zeroProbability);
      std::vector<double> values(card * rows);
      for (std::size_t r = 0; r < rows; ++r) {  // the child first, so fastest: row r is contiguous
        double z = 0;
        for (std::size_t c = 0; c < card; ++c) z += values[r * card + c] = zero(rng_) ? 0.0 : std::exp(normal(rng_));
        if (z == 0) z = values[r * card] = 1.0;
        for (std::size_t c = 0; c < card; ++c) values[r * card + c] /= z;
      }
      g.addFactor(Factor(std::move(vars), std::move(cards), std::move(values)));
    }
    return g;
  }
  std::size_t uniform(std::size_t lo, std::size_t hi) {
    return std::uniform_int_distribution<std::size_t>(lo, hi)(rng_);
  }
  std::mt19937_64& rng() { return rng_; }

 private:
  FactorGraph variables(std::size_t n) {
    FactorGraph g;
    for (std::size_t i = 0; i < n; ++i) g.addVariable(Variable("v" + std::to_string(i), uniform(opt_.minCard, opt_.maxCard)));
    return g;
  }
  void addUnaries(FactorGraph& g) {
    if (!opt_.unaries) return;
    for (VarId v = 0; v < g.numVariables(); ++v) addFactor(g, {v}, /*allowZeros=*/false);
  }
  void addFactor(FactorGraph& g, std::vector<VarId> vars, bool allowZeros = true) {
    std::vector<std::size_t> cards;
    for (VarId v : vars) cards.push_back(g.variable(v).card());
    std::size_t n = 1;
    for (auto c : cards) n *= c;
    std::normal_distribution<double> normal(0.0, opt_.logScale);
    std::bernoulli_distribution zero(allowZeros ? opt_.zeroProbability : 0.0);
    std::vector<double> values(n);
    for (double& x : values) x = zero(rng_) ? 0.0 : std::exp(normal(rng_));
    if (std::all_of(values.begin(), values.end(), [](double x) { return x == 0.0; })) values[0] = 1.0;
    g.addFactor(Factor(std::move(vars), std::move(cards), std::move(values)));
  }

  std::mt19937_64 rng_;
  RandomModelOptions opt_;
};

}  // namespace loci::testing
