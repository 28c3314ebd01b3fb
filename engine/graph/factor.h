// A dense factor (potential table) over a set of discrete variables.
//
// Memory layout (the one layout of loci): the scope is kept sorted by VarId, and the
// table is stored with the FIRST scope variable changing fastest, so for scope
// (v0, v1, ..., vk) with cards (c0, ..., ck) the entry of states (s0, ..., sk) is at
//   s0 + c0 * (s1 + c1 * (s2 + ...)),   i.e. stride(v_i) = c0 * ... * c_{i-1}.
// This equals libDAI's .fg order; UAI files (last variable fastest) are permuted on
// read and write.
//
// A factor lives either in linear space (values are potentials >= 0) or in log space
// (values are log-potentials, -inf for a hard zero). Operations keep the space of their
// operands; mixing spaces is an error.
#pragma once

#include <cstddef>
#include <iosfwd>
#include <span>
#include <string>
#include <vector>

#include "engine/graph/variable.h"

namespace loci {

enum class Space { Linear, Log };

class Factor {
 public:
  // The scalar 1 (empty scope).
  Factor() = default;
  // `values` are listed for `vars` in the given order, first variable fastest. `vars`
  // need not be sorted; the constructor sorts and permutes. Duplicates are an error.
  Factor(std::vector<VarId> vars, std::vector<std::size_t> cards, std::vector<double> values,
         Space space = Space::Linear);
  // A table of one value everywhere.
  static Factor constant(std::vector<VarId> vars, std::vector<std::size_t> cards, double value,
                         Space space = Space::Linear);
  static Factor scalar(double value, Space space = Space::Linear);

  const std::vector<VarId>& vars() const { return vars_; }
  const std::vector<std::size_t>& cards() const { return cards_; }
  const std::vector<double>& values() const { return values_; }
  std::vector<double>& values() { return values_; }
  std::size_t size() const { return values_.size(); }
  std::size_t arity() const { return vars_.size(); }
  Space space() const { return space_; }
  double operator[](std::size_t i) const { return values_[i]; }
  double& operator[](std::size_t i) { return values_[i]; }

  bool contains(VarId v) const;
  // Position of v in the scope; throws InvalidArgument when absent.
  std::size_t position(VarId v) const;
  std::size_t stride(VarId v) const;
  // Linear index of the states of the scope variables (in scope order).
  std::size_t index(std::span<const std::size_t> states) const;
  // Value at a full assignment indexed by VarId (entries of other variables ignored).
  double valueAt(std::span<const std::size_t> assignment) const;

  Factor operator*(const Factor& other) const;
  Factor& operator*=(const Factor& other);
  // Entry-wise quotient with 0/0 = 0 (linear) or -inf - -inf = -inf (log); other's scope
  // must be a subset of this scope.
  Factor operator/(const Factor& other) const;

  // Keep only `keep` (a subset of the scope, any order), summing (or maximising) out the rest.
  Factor sumMarginal(const std::vector<VarId>& keep) const;
  Factor maxMarginal(const std::vector<VarId>& keep) const;
  Factor sumOut(VarId v) const;
  Factor maxOut(VarId v) const;
  // Condition on v = state: v leaves the scope.
  Factor reduce(VarId v, std::size_t state) const;

  // Sum of the entries (linear), or log-sum-exp (log).
  double total() const;
  // Largest entry, in the factor's own space.
  double maxValue() const;
  // Scaled to total 1 (linear) or log-total 0 (log). Throws ZeroMass when all zero.
  Factor normalized() const;
  Factor toLog() const;
  Factor toLinear() const;
  Factor inSpace(Space s) const { return s == Space::Log ? toLog() : toLinear(); }

  void print(std::ostream& os, const std::string& label = "") const;
  // Same scope, same space, entries within tol (equal infinities match).
  bool equals(const Factor& other, double tol = 1e-9) const;

 private:
  Factor marginalize(const std::vector<VarId>& keep, bool useMax) const;

  std::vector<VarId> vars_;
  std::vector<std::size_t> cards_;
  std::vector<double> values_{1.0};
  Space space_ = Space::Linear;
};

std::ostream& operator<<(std::ostream& os, const Factor& f);

// Product of the number of states; throws ModelTooLarge on overflow.
std::size_t tableSize(std::span<const std::size_t> cards);

// log(exp(a) + exp(b)) without overflow; -inf when both are -inf.
double logAdd(double a, double b);

}  // namespace loci
