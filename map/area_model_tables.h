// The model tables every area of the conceptual map shares, computed once from the
// knowledge: p(value | category) per property, the Poisson count distribution per
// object class (the last state takes the tail), and the connectivity potential. Each
// is laid out as the factor (category(a), leaf) with category fastest, so
//   property[P][c + nc * x] = p(P = x | c),   count[k][c + nc * n] = p(n objects of k | c),
//   connectivity[x + nc * y] = phi(x, y).
// ConceptualMapGraph (the full graph) and CategoryGraph (the leaves summed out) both
// read them here.
#pragma once

#include <cstddef>
#include <vector>

#include "kb/default/default_knowledge.h"

namespace loci {

struct AreaModelTables {
  AreaModelTables(const DefaultKnowledge& k, std::size_t maxCount);

  std::size_t numCategories = 0;
  std::size_t maxCount = 0;
  std::vector<std::vector<double>> property, count;
  std::vector<double> connectivity;

  std::size_t numLeaves() const { return property.size() + count.size(); }
  // Leaf l: the properties first, then the object classes.
  const std::vector<double>& leafTable(std::size_t l) const {
    return l < property.size() ? property[l] : count[l - property.size()];
  }
  std::size_t leafCard(std::size_t l) const { return leafTable(l).size() / numCategories; }
};

}  // namespace loci
