// Unexplored space behind the map's frontiers, for object search (docs/object-search.md,
// "Exploration"). A frontier is a doorway that leads out of the known map: a connected
// cluster of door places whose non-door neighbours all lie in one area (the doorway
// links that area to nothing yet). Behind it lies a placeholder: a room not yet seen,
// with a category belief from the room-connectivity potentials phi(c, c') of the
// knowledge given the known neighbour's category,
//     P(placeholder = c') = sum_c P(neighbour = c) phi(c, c') / sum_c'' phi(c, c''),
// i.e. phi normalised over its second argument as P(c' | c) (the placeholder has no
// evidence of its own, and the known map's beliefs are left as they are), and the
// probability that it holds an object of a class from the object-class model,
//     P(class present) = sum_c' P(placeholder = c') (1 - exp(-lambda_class(c'))).
#pragma once

#include <string>
#include <vector>

#include "kb/default/default_knowledge.h"
#include "kb/instance/map_state.h"

namespace loci {

struct Frontier {
  std::vector<PlaceId> doors;  // the door places of the doorway, sorted
  AreaId neighbour = 0;        // the known area on this side
};

// Every frontier of the map, ordered by their smallest door place.
std::vector<Frontier> findFrontiers(const MapState& state);

// The placeholder's category belief given the neighbour's (one entry per category of
// the knowledge). Throws InvalidArgument when the sizes differ or the belief is not a
// distribution.
std::vector<double> placeholderCategoryBelief(const DefaultKnowledge& knowledge, const std::vector<double>& neighbour);

// P(at least one object of the class) under a category belief. Throws InvalidArgument
// for a class without an object-class model.
double presenceUnderBelief(const DefaultKnowledge& knowledge, const std::vector<double>& categoryBelief,
                           const std::string& objectClass);

}  // namespace loci
