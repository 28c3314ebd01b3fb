// Internal to the junction tree, not a public header: how a clique's factors and its
// children's messages are grouped into few tables before they enter the clique table,
// so that a clique with dozens of factors or hundreds of children is touched once per
// group (see the speed note in junction_tree.h).
#pragma once

#include <cstddef>
#include <vector>

#include "engine/exact/clique_tree.h"
#include "engine/exact/table_walk.h"
#include "engine/graph/factor_graph.h"

namespace loci::jt {

// A table over some of a clique's variables (in the clique's order), scaled to a largest
// entry of 1, in linear and log form, with the walk that multiplies it into the clique.
struct Piece {
  std::vector<VarId> vars;
  std::vector<std::size_t> cards;
  std::vector<double> linear;
  std::vector<double> log;
  double logMax = 0.0;    // log of the scale removed
  bool allZero = false;
  double logRange = 0.0;  // log(max / smallest nonzero entry)
  TableWalk walk;
};

// Children whose messages are multiplied together (in a table over the union of their
// separators) before entering their parent's clique: a hub clique with hundreds of
// small children is then touched once per group, not once per child.
struct Inbox {
  std::vector<std::size_t> children;
  std::vector<VarId> vars;         // union of the separators, in the clique's order
  std::vector<std::size_t> cards;
  std::size_t size = 1;
  TableWalk intoClique;            // clique entry -> group table entry
  std::vector<TableWalk> fromChild;  // group table entry -> child's separator entry
};

// Groups a clique's factors into few pieces of moderate size. Factors are taken by their
// last variable in the clique order so that pieces cover runs of neighbouring dimensions.
std::vector<Piece> makePieces(const FactorGraph& g, const CliqueTree::Node& node);

// Groups the children of node p (their messages) the same way, by the last variable of
// their separators.
std::vector<Inbox> makeInboxes(const std::vector<CliqueTree::Node>& nodes, std::size_t p,
                               const std::vector<std::size_t>& children);

// The separator of a node with its parent: the variables after its own ones.
std::vector<VarId> separatorVars(const CliqueTree::Node& n);
std::vector<std::size_t> separatorCards(const CliqueTree::Node& n);

}  // namespace loci::jt
