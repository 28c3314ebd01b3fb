// A qualitative description of a scene from truth values of On, In and On_t: the direct
// relations only, so a dialogue system can say "the book is in the box on the table".
//
// Rule (x, y, z distinct objects):
//   - "x in y"  for In(x,y), unless it is implied through another object:
//               exists z. (In(x,z) or On_t(x,z)) and In(z,y)   (axioms (7) and (8));
//   - "x on y"  for On(x,y) (On is direct support by definition; On_t is never said),
//               except that with inTakesPrecedence, when "x in y" is said, "x on y" is
//               not: the reference notes that "in" takes linguistic precedence (footnote
//               to eq. (14): a ball in a bowl is also supported by it).
// Sentences come in object order of the trajector, then of the landmark.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "scene/relation_values.h"
#include "perception/spatial_relation.h"

namespace loci {

struct DescriptionParams {
  bool inTakesPrecedence = true;
};

struct DescriptionSentence {
  SpatialRelation relation = SpatialRelation::On;  // On or In
  std::size_t trajector = 0;
  std::size_t landmark = 0;
  std::string text;  // "A on B"
};

std::vector<DescriptionSentence> describeScene(const std::vector<std::string>& names, const RelationValues& truth,
                                               const DescriptionParams& params = {});

// The texts alone.
std::vector<std::string> describeSceneText(const std::vector<std::string>& names, const RelationValues& truth,
                                           const DescriptionParams& params = {});

}  // namespace loci
