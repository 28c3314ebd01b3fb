#include "engine/graph/clamped_graph.h"

#include <cmath>
#include <limits>

#include "engine/base/error.h"

namespace loci {

ClampedGraph::ClampedGraph(const FactorGraph& g, const Evidence& e) : n_(g.numVariables()) {
  e.validate(g);
  LOCI_REQUIRE(e.soft().empty(), "ClampedGraph: soft evidence is not supported (clamps only)");
  clamp_.assign(n_, std::nullopt);
  cards_ = g.cards();
  for (auto [v, s] : e.hard()) clamp_[v] = s;
  reducedId_.assign(n_, std::nullopt);
  for (VarId v = 0; v < n_; ++v)
    if (!clamp_[v]) {
      reducedId_[v] = static_cast<VarId>(original_.size());
      original_.push_back(v);
      reduced_.addVariable(g.variable(v));
    }

  std::vector<VarId> vars;
  std::vector<std::size_t> cards, strides, states;
  std::vector<double> values;
  for (const Factor& f : g.factors()) {
    // Offset of the clamped states; strides of the free variables.
    std::size_t base = 0, stride = 1;
    vars.clear();
    cards.clear();
    strides.clear();
    for (std::size_t k = 0; k < f.arity(); ++k) {
      const VarId v = f.vars()[k];
      if (clamp_[v]) {
        base += *clamp_[v] * stride;
      } else {
        vars.push_back(*reducedId_[v]);
        cards.push_back(f.cards()[k]);
        strides.push_back(stride);
      }
      stride *= f.cards()[k];
    }
    if (vars.empty()) {
      const double x = f[base];
      logConstant_ += f.space() == Space::Log ? x : (x > 0.0 ? std::log(x) : -std::numeric_limits<double>::infinity());
      continue;
    }
    if (vars.size() == f.arity()) {
      std::vector<VarId> renamed = vars;
      reduced_.addFactor(Factor(std::move(renamed), f.cards(), f.values(), f.space()));
      continue;
    }
    // Odometer over the free variables, first fastest (the reduced table's order).
    values.assign(tableSize(cards), 0.0);
    states.assign(vars.size(), 0);
    std::size_t idx = base;
    for (std::size_t i = 0; i < values.size(); ++i) {
      values[i] = f[idx];
      for (std::size_t k = 0; k < vars.size(); ++k) {
        idx += strides[k];
        if (++states[k] < cards[k]) break;
        idx -= strides[k] * cards[k];
        states[k] = 0;
      }
    }
    reduced_.addFactor(Factor(vars, cards, values, f.space()));
  }
}

std::optional<VarId> ClampedGraph::reducedId(VarId v) const {
  LOCI_REQUIRE(v < n_, "ClampedGraph: no variable " + std::to_string(v));
  return reducedId_[v];
}

std::vector<std::size_t> ClampedGraph::expand(const std::vector<std::size_t>& reducedAssignment) const {
  LOCI_REQUIRE(reducedAssignment.size() == original_.size(), "ClampedGraph::expand: assignment size");
  std::vector<std::size_t> full(n_, 0);
  for (VarId v = 0; v < n_; ++v)
    if (clamp_[v]) full[v] = *clamp_[v];
  for (std::size_t i = 0; i < original_.size(); ++i) full[original_[i]] = reducedAssignment[i];
  return full;
}

std::vector<std::size_t> ClampedGraph::restrict(const std::vector<std::size_t>& fullAssignment) const {
  LOCI_REQUIRE(fullAssignment.size() == n_, "ClampedGraph::restrict: assignment size");
  std::vector<std::size_t> out(original_.size());
  for (std::size_t i = 0; i < original_.size(); ++i) out[i] = fullAssignment[original_[i]];
  return out;
}

std::vector<std::vector<double>> ClampedGraph::expandMarginals(const std::vector<std::vector<double>>& reduced) const {
  LOCI_REQUIRE(reduced.size() == original_.size(), "ClampedGraph::expandMarginals: marginal count");
  std::vector<std::vector<double>> out(n_);
  for (VarId v = 0; v < n_; ++v)
    if (clamp_[v]) {
      out[v].assign(cards_[v], 0.0);
      out[v][*clamp_[v]] = 1.0;
    } else {
      out[v] = reduced[*reducedId_[v]];
    }
  return out;
}

}  // namespace loci
