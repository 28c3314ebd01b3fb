// Builds a FactorGraph from a Bayesian network read from a file (BIF, XMLBIF): the
// variables with their state names, then one conditional table per variable, checked
// as they come. Every refusal is a PositionedFormatError at the position the reader
// passes: a duplicate or empty name, an undeclared parent, a second table for a
// variable, a row given twice or missing, a row that does not sum to 1 (within
// kCptTolerance), a directed cycle, a variable without a table. Table sizes are
// charged to IoLimits::maxMemoryBytes before they are allocated.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "engine/graph/factor_graph.h"
#include "engine/io/io_limits.h"
#include "engine/io/text_tokens.h"

namespace loci {

class BayesNetBuilder {
 public:
  // Largest |sum of a CPT row - 1| accepted.
  static constexpr double kCptTolerance = 1e-6;

  BayesNetBuilder(std::string file, IoLimits limits) : file_(std::move(file)), limits_(limits) {}

  void addVariable(const std::string& name, std::vector<std::string> states, TextPosition at);
  // A declared variable, or a failure at `at` naming what the name was for.
  VarId variable(std::string_view name, TextPosition at, const char* role) const;
  const Variable& declared(VarId v) const { return g_.variable(v); }
  // A state of v by name.
  std::size_t state(VarId v, std::string_view name, TextPosition at) const;

  // Starts the table of `child` given `parents` (in the file's order); returns its handle.
  std::size_t beginCpt(VarId child, std::vector<VarId> parents, TextPosition at);
  std::size_t rows(std::size_t cpt) const { return cpts_[cpt].rows; }
  std::size_t childCard(std::size_t cpt) const { return g_.variable(cpts_[cpt].child).card(); }
  // The row of the parents' states (in the table's parent order): the child's probabilities.
  void setRow(std::size_t cpt, std::span<const std::size_t> parentStates, std::span<const double> probs,
              TextPosition at);
  // The whole table: `childFastest` lists each row's child states together (XMLBIF);
  // otherwise the child is the slowest index (BIF's `table`). The rows have the last
  // parent fastest.
  void setTable(std::size_t cpt, std::span<const double> values, bool childFastest, TextPosition at);
  // The row used for every row not given (BIF's `default`).
  void setDefault(std::size_t cpt, std::span<const double> probs, TextPosition at);

  // Checks that every variable has a table with every row and that the parents form no
  // cycle; `end` is blamed when the file declares no variable.
  FactorGraph finish(TextPosition end);

 private:
  struct Cpt {
    VarId child = 0;
    std::vector<VarId> parents;
    std::size_t rows = 1;
    std::vector<double> values;  // rows * childCard, row-major, the child fastest
    std::vector<bool> set;       // per row
    std::optional<std::vector<double>> fallback;
    TextPosition at;
  };
  [[noreturn]] void fail(TextPosition at, const std::string& what) const;
  void charge(double bytes, const std::string& what, TextPosition at);
  void checkRow(const Cpt& c, std::size_t row, std::span<const double> probs, TextPosition at) const;
  std::string rowName(const Cpt& c, std::size_t row) const;
  void checkAcyclic() const;

  std::string file_;
  IoLimits limits_;
  double charged_ = 0;
  FactorGraph g_;
  std::vector<TextPosition> declaredAt_;
  std::vector<Cpt> cpts_;
  std::unordered_map<VarId, std::size_t> cptOf_;
};

}  // namespace loci
