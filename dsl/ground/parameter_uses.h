// Which entries of a grounding's tables read which param("path") values, and how: what
// learning (learn/) needs to rewrite the tables for new values and to differentiate
// their logarithms. Each distinct interpolated path is one value, shared by every
// ground factor that reads it. With v the path's value, an entry is
//   Potential    v                               (a potential entry; v >= 0)
//   CptEntry     v_s for each param entry s of a cpt row (literal entries stay; rows sum to 1)
//   PoissonRate  Poisson(k; v) for k < N, the tail P(n >= N) at the last state N
//   LogWeight    e^v where the formula holds, 1 elsewhere      (`weight v`)
//   Probability  v where the formula holds, 1 - v elsewhere    (`prob v`)
// and the derivatives of the log entries with respect to v are
//   1/v;  1/v_s;  (k - v)/v, and Poisson(N-1; v)/P(n >= N) at the tail;  [holds];
//   [holds]/v - [!holds]/(1 - v).
#pragma once

#include <cstddef>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "dsl/parser/source_pos.h"

namespace loci::dsl {

enum class ParamRole { Potential, CptEntry, PoissonRate, LogWeight, Probability };
std::string toString(ParamRole r);

// One factor's reading of parameter values.
struct ParamUse {
  static constexpr std::size_t kLiteral = std::numeric_limits<std::size_t>::max();

  ParamRole role = ParamRole::Potential;
  std::size_t factor = 0;  // the ground factor (GroundModel::graph)
  // Entries of the factor's table (storage order, engine/graph/factor.h):
  //   Potential: the one entry; CptEntry: the row, child states in order;
  //   PoissonRate: the row, k = 0..N; LogWeight, Probability: where the formula holds
  //   (every other entry of the table reads 1, or 1 - v).
  std::vector<std::size_t> entries;
  // The values read: CptEntry one per entry (kLiteral for a literal number); else one.
  std::vector<std::size_t> values;
};

class ParameterUses {
 public:
  // The value index of `path`, added on first use with the number the grounding read
  // (its value in the parameter set, or the fallback) and where it was read.
  std::size_t value(const std::string& path, double initial, const SourcePos& pos);
  void add(ParamUse use) { uses_.push_back(std::move(use)); }

  const std::vector<std::string>& paths() const { return paths_; }
  std::optional<std::size_t> find(const std::string& path) const;
  const std::vector<double>& initial() const { return initial_; }  // per value
  const SourcePos& pos(std::size_t value) const { return pos_[value]; }
  const std::vector<ParamUse>& uses() const { return uses_; }
  bool empty() const { return paths_.empty(); }

  // Writes the logarithms of the entries `use` determines, for `values` (one per path),
  // into `logTable` (the factor's whole table, storage order). Log domain throughout.
  static void fillLog(const ParamUse& use, std::span<const double> values, std::span<double> logTable);
  // gradient[v] += sum over the factor's entries e of weights[e] * d log entry_e / d v,
  // for the values `use` reads (weights: one per entry of the factor's table).
  static void accumulate(const ParamUse& use, std::span<const double> values, std::span<const double> weights,
                         std::span<double> gradient);

 private:
  std::vector<std::string> paths_;
  std::vector<double> initial_;
  std::vector<SourcePos> pos_;
  std::unordered_map<std::string, std::size_t> index_;
  std::vector<ParamUse> uses_;
};

// The truncated Poisson row over 0..last, as logarithms: log Poisson(k; lambda) for
// k < last and log P(n >= last) at `last` (lambda >= 0; log 0 = -inf).
std::vector<double> truncatedPoissonLogRow(double lambda, std::size_t last);
// d log row_k / d lambda for the same row (lambda > 0).
std::vector<double> truncatedPoissonLogRowDerivative(double lambda, std::size_t last);

}  // namespace loci::dsl
