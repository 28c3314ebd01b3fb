// The flat structure loopy belief propagation runs on, built once from a factor graph.
//
// Factors of arity >= 2 ("message factors") exchange messages with their variables
// along edges. Unary factors fold into a per-variable local potential psi (their
// messages would be constant), and arity-0 factors are constants of Z.
//
// Edges are numbered variable-major: the edges of variable v are
// varEdgeBegin[v] .. varEdgeBegin[v+1]-1 in increasing factor index, so the messages
// into one variable lie next to each other in one contiguous message array
// (edge e's message, card(v) entries, at msgOff[e]). factorEdges lists, for a message
// factor, its edges in scope order. Everything is plain index arrays: no maps, no
// per-edge allocations.
#pragma once

#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <vector>

#include "engine/graph/factor_graph.h"

namespace loci {

enum class FactorRole : std::uint8_t { Constant, Unary, Message };

class BPLayout {
 public:
  BPLayout() = default;
  explicit BPLayout(const FactorGraph& g);

  std::size_t numVariables() const { return card.size(); }
  std::size_t numFactors() const { return role.size(); }
  std::size_t numEdges() const { return edgeVar.size(); }
  std::size_t numMessageEntries() const { return msgOff.back(); }
  std::uint32_t degree(std::uint32_t v) const { return varEdgeBegin[v + 1] - varEdgeBegin[v]; }
  std::uint32_t arity(std::size_t a) const { return factorEdgeBegin[a + 1] - factorEdgeBegin[a]; }

  void print(std::ostream& os) const;

  // Variables.
  std::vector<std::uint32_t> card;
  std::vector<std::uint32_t> varEdgeBegin;  // n + 1
  std::vector<std::uint32_t> psiOff;        // n + 1: psi_v at psiOff[v], card(v) entries
  std::vector<std::uint32_t> unaryBegin;    // n + 1: unary factors of v in unaryFactors
  std::vector<std::uint32_t> unaryFactors;
  // Edges.
  std::vector<std::uint32_t> edgeFactor, edgeVar, edgePos;  // factor, variable, position in scope
  std::vector<std::uint32_t> msgOff;                        // E + 1
  // Factors.
  std::vector<FactorRole> role;
  std::vector<std::uint32_t> factorEdgeBegin;  // F + 1 (empty for unary and constant factors)
  std::vector<std::uint32_t> factorEdges;
  std::vector<std::size_t> tableOff;  // F + 1: working tables of unary and message factors
  std::size_t maxCard = 1, maxArity = 0, maxTable = 1;
};

}  // namespace loci
