// spatialComponents: the independent parts of a spatial-axiom problem in the sparse
// convention (pairs not listed are exactly 0), each with its own objects and entries.
//
// Two non-base objects are linked when one can be on or in the other (an entry with a
// perceived value other than exactly 0, or with none). The weight of a world is the
// product of its objects' row weights, and every axiom condition of an object (its
// support, container, In and On_t sets: scene/spatial_forest.h) involves only objects
// it is linked to, directly or through others; base objects carry no rows. So the
// worlds of the whole problem are the products of the components' worlds: log Z is the
// sum of their log Z, each marginal is its component's, the MAP is the union of theirs.
#pragma once

#include <cstddef>
#include <vector>

#include "perception/perceive_relations.h"

namespace loci {

struct SpatialComponent {
  // Ascending global indices: the linked non-base objects and the base objects they
  // name. Entries' objects are positions in this list.
  std::vector<std::size_t> objects;
  std::vector<bool> base;                   // per position in `objects`
  std::vector<PerceivedRelation> perceived;  // the entries of these objects, renumbered
};

// The components of every non-base object, ordered by their smallest object. Entries
// with a bad object index are left to the solvers' checks: such an entry makes the
// whole problem one component, so the error is reported as without the split.
std::vector<SpatialComponent> spatialComponents(const std::vector<bool>& base,
                                                const std::vector<PerceivedRelation>& perceived);

}  // namespace loci
