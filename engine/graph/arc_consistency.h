// Generalised arc consistency over the hard zeros of a factor graph: the states each
// variable can take in some assignment of nonzero probability, over-approximated.
//
// A state s of variable v is removed when some factor a holding v has no entry with
// x_v = s that is nonzero and whose other states are all still in their domains:
//   D_v <- { s in D_v : for all a in N(v), exists x_a with x_v = s, f_a(x_a) > 0,
//                       x_u in D_u for u in a }.
// Revisions run from a queue of factors (AC-3 style) until nothing changes. Only states
// in no solution are removed, so conditioning on the variables left with one state
// (or dropping the removed states) leaves the distribution unchanged; an empty domain
// proves Z = 0.
#pragma once

#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

#include "engine/graph/evidence.h"
#include "engine/graph/factor_graph.h"

namespace loci {

class ArcConsistency {
 public:
  using Domains = std::vector<std::vector<bool>>;  // [VarId][state]

  // The domains after propagation, or nullopt when one becomes empty.
  static std::optional<Domains> run(const FactorGraph& g);
  // Clamps for every variable whose domain is a single state (nullopt: Z = 0).
  static std::optional<Evidence> forcedStates(const FactorGraph& g);
  // Whether some entry of `marginals` is exactly 0 (if none, keptZeros is empty).
  static bool anyZero(const std::vector<std::vector<double>>& marginals);
  // The entries of `marginals` (per VarId) that are exactly 0 at a state `domains` (a
  // result of run()) keeps: zeros that no hard zero explains (underflow of an
  // approximate belief), in VarId and state order. None when domains is nullopt (Z = 0).
  static std::vector<std::pair<VarId, std::size_t>> keptZeros(const std::optional<Domains>& domains,
                                                              const std::vector<std::vector<double>>& marginals);
};

}  // namespace loci
