// The flat structure loopy belief propagation runs on, built once from a factor graph
// and grown in place when variables and factors are appended (append()).
//
// Factors of arity >= 2 ("message factors") exchange messages with their variables
// along edges. Unary factors fold into a per-variable local potential psi (their
// messages would be constant), and arity-0 factors are constants of Z.
//
// Edges live in slots. The edges of variable v are the slots varEdgeBegin[v] ..
// varEdgeEnd[v]-1, in increasing factor index, so the messages into one variable lie
// next to each other in one contiguous message array (slot e's message, card of its
// variable entries, at msgOff[e]). A layout built from a graph is variable-major with
// no free slot. Appending keeps every slot where it is: a new edge of v goes into v's
// spare capacity (varEdgeEnd[v] .. varEdgeCap[v]-1); when that is full, v's edges move
// to fresh slots at the end with twice the capacity, and their old slots become holes.
// So appending costs what it appends (amortised), and a free slot (spare or hole) has
// edgeFactor == kFreeSlot and keeps the message room of its variable. factorEdges
// lists, for a message factor, its edges in scope order. Everything is plain index
// arrays: no maps, no per-edge allocations.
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
  static constexpr std::uint32_t kFreeSlot = 0xFFFFFFFFu;

  // Variable v's edges that append() moved: count edges from slot `from` to slot `to`.
  struct EdgeMove {
    std::uint32_t var, from, to, count;
  };

  BPLayout() = default;
  explicit BPLayout(const FactorGraph& g);

  // Appends g's variables from numVariables() on and its factors from numFactors() on
  // (g is the graph of this layout with them appended). Returns the moves of existing
  // edges; every other existing slot and offset stays.
  std::vector<EdgeMove> append(const FactorGraph& g);

  std::size_t numVariables() const { return card.size(); }
  std::size_t numFactors() const { return role.size(); }
  std::size_t numEdges() const { return edges_; }                 // live edges
  std::size_t numSlots() const { return edgeVar.size(); }         // live and free
  std::size_t numHoles() const { return holes_; }                 // free slots of no variable
  std::size_t numMessageEntries() const { return msgOff.back(); }  // of all slots
  bool live(std::uint32_t e) const { return edgeFactor[e] != kFreeSlot; }
  std::uint32_t degree(std::uint32_t v) const { return varEdgeEnd[v] - varEdgeBegin[v]; }
  std::uint32_t arity(std::size_t a) const { return factorEdgeBegin[a + 1] - factorEdgeBegin[a]; }

  void print(std::ostream& os) const;

  // Variables.
  std::vector<std::uint32_t> card;
  std::vector<std::uint32_t> varEdgeBegin, varEdgeEnd, varEdgeCap;  // n each
  std::vector<std::uint32_t> psiOff;        // n + 1: psi_v at psiOff[v], card(v) entries
  std::vector<std::uint32_t> unaryBegin;    // n + 1: unary factors of v in unaryFactors
  std::vector<std::uint32_t> unaryFactors;
  // Edge slots.
  std::vector<std::uint32_t> edgeFactor, edgeVar, edgePos;  // factor, variable, position in scope
  std::vector<std::uint32_t> msgOff;                        // slots + 1
  // Factors.
  std::vector<FactorRole> role;
  std::vector<std::uint32_t> factorEdgeBegin;  // F + 1 (empty for unary and constant factors)
  std::vector<std::uint32_t> factorEdges;
  std::vector<std::size_t> tableOff;  // F + 1: working tables of unary and message factors
  std::size_t maxCard = 1, maxArity = 0, maxTable = 1;

 private:
  void addVariable(std::uint32_t c);
  void addFactor(const Factor& f);
  // Appends one free slot of variable v.
  void addSlot(std::uint32_t v);
  // Moves v's edges to fresh slots at the end, with room for `room` edges in all.
  EdgeMove relocate(std::uint32_t v, std::uint32_t room);

  std::size_t edges_ = 0, holes_ = 0;
};

}  // namespace loci
