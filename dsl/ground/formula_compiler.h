// Turns a ground formula into factors whose tables stay small, however wide the
// formula (an existential over n instances is an n-ary or).
//
// A formula over at most maxVars variables becomes one table. A wider one is cut with
// auxiliary boolean variables defined by hard equivalences (Tseitin-style):
//   an n-ary or/and  c_1 op ... op c_n  becomes the chain
//     a_1 <-> (group_1),  a_k <-> a_{k-1} op (group_k),  result = a_m op (rest),
//   where each group holds as many children as fit in maxVars - 1 variables;
//   a wide child of an iff or a negation is replaced by an auxiliary for it.
// Each auxiliary is a deterministic function of the original variables (its hard
// factor is 1 exactly when it equals the subformula), so summing the auxiliaries out
// gives back the direct table: the marginals of the original variables are exactly
// those of the direct semantics. Sizes: O(#literals) factors of <= 2^(maxVars+1) entries.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "dsl/ground/propositional.h"
#include "engine/graph/factor.h"
#include "engine/graph/factor_graph.h"

namespace loci::dsl {

struct FormulaCompilerParams {
  std::size_t maxVars = 8;  // widest table (in variables) built directly (aux tables: maxVars + 1)
};

class FormulaCompiler {
 public:
  using Params = FormulaCompilerParams;

  // `newAux()` adds a fresh boolean variable to the graph and returns its id;
  // `emitAux(f)` receives each auxiliary's hard equivalence factor; `card(v)` gives a
  // variable's number of states.
  FormulaCompiler(Params p, std::function<VarId()> newAux, std::function<void(Factor)> emitAux,
                  std::function<std::size_t(VarId)> card)
      : params_(p), newAux_(std::move(newAux)), emitAux_(std::move(emitAux)), card_(std::move(card)) {}

  // Reduces `f` to an equivalent formula over at most maxVars variables (adding
  // auxiliaries as needed).
  Prop reduce(Prop f);
  // The table of `f` (over its variables): value(sat) where sat = f holds.
  Factor table(const Prop& f, double whenTrue, double whenFalse) const;

 private:
  Prop auxFor(Prop f);
  Prop chain(Prop f);

  Params params_;
  std::function<VarId()> newAux_;
  std::function<void(Factor)> emitAux_;
  std::function<std::size_t(VarId)> card_;
};

}  // namespace loci::dsl
