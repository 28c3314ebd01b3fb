// One group's working state inside the Likelihood (internal to learn/likelihood*.cpp):
// which factors read values, their log tables, the normalisers that depend on values,
// and the counts of the complete records.
#pragma once

#include <string>
#include <vector>

#include "learn/likelihood.h"

namespace loci::learn {

struct Likelihood::Group {
  TrainingGroup* g;
  std::vector<std::size_t> dependent;              // factors some use writes
  std::vector<std::vector<std::size_t>> usesOf;    // per factor: its uses
  std::vector<bool> wanted;                        // factors whose weights the gradient needs
  std::vector<const dsl::ChainComponent*> normalised;  // components whose normaliser depends on values
  std::vector<std::vector<double>> logTables;      // per factor
  std::vector<std::vector<double>> counts;         // per factor: complete records' counts
  std::vector<std::size_t> incomplete;             // records (positions in g->records) with hidden variables
  std::vector<std::size_t> componentOf;            // per variable: its chain component
  std::vector<std::vector<std::size_t>> childComponents;  // per component: those with a parent in it

  explicit Group(TrainingGroup& group);

  const std::vector<dsl::ParamUse>& uses() const { return g->model.parameters.uses(); }
  // The group's values (its ParameterUses indices) from the set's values per path.
  std::vector<double> localValues(const std::vector<double>& values) const;
  bool onlyAuxiliaryHidden(const BoundRecord& r) const;
  // The auxiliary variables are functions of the others: their one feasible
  // assignment (DataError at `where` when there is none).
  void completeAuxiliaries(BoundRecord& r, const std::string& where) const;
  // Barren parts of a record: the chain components it hides entirely that are a single
  // cpt, poisson or function (each row sums to 1) and have only such components below
  // them. Summing them out leaves the rest of the joint unchanged (a factor 1), so they
  // can be left out. Per factor, whether it belongs to one; empty when some hidden
  // variable lies outside them (the record needs inference).
  std::vector<bool> barrenFactors(const BoundRecord& r) const;
  // "the model factor of 'NAME' (x=A) at FILE:LINE:COL", the first factor 0 at x.
  // `skip` (may be empty) marks factors left out.
  std::string zeroFactor(const std::vector<std::size_t>& x, const std::vector<bool>& skip) const;
};

}  // namespace loci::learn
