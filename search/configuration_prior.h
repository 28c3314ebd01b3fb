// The prior over the configurations of object search (docs/object-search.md, "Where the
// numbers come from"): which room holds the target, and in each room the chains
// "target ON|IN landmark ... IN room" with their probabilities.
//
// Rooms. Each room r holds at least one object of the target class with probability
// q_r (the conceptual map's P(count >= 1), or a placeholder's). The search is for one
// object, so the rooms are conditioned on at most one holding it:
//     P(r) = o_r / (1 + sum_s o_s),  P(absent) = 1 / (1 + sum_s o_s),  o_r = q_r / (1 - q_r),
// the odds of each room (a room with q_r = 1 takes all the mass; two are contradictory).
//
// Chains, given the target is in the room. An object X (the target, then each landmark
// it is ON or IN) is directly ON or IN at most one landmark Y of the room that is not yet
// in its chain, with weight
//     w(X rel Y) = P(rel(X, Y)) from the scene reasoner's marginals when X and Y were
//                  both perceived in the room's scene,
//                = P(class X rel class Y) (the knowledge's relation priors) * P(Y in the
//                  room) / (number of the room's landmarks of Y's class) otherwise;
// weights above 1 in sum are scaled to sum 1, and the rest, 1 - sum_Y w(X rel Y), is
// "X IN room" (the chain ends). A chain's weight is the product over its links; chains
// stop at maxLinks links (the last object then IN the room with the rest of its mass).
// Chains of weight 0 are left out. The weights of a room's chains sum to 1, and a
// configuration's prior is P(r) times its chain's weight.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "kb/default/relation_priors.h"
#include "search/search_configuration.h"

namespace loci {

struct ConfigurationPriorParams {
  std::size_t maxLinks = 3;
};

// A landmark the room may hold: a perceived object (located, presence 1) or the
// prototype of a class (unlocated, with the probability that the room holds one).
struct RoomLandmark {
  ChainObject object;
  std::string objectClass;
  double presence = 1.0;
  bool perceived = false;
};

// P(relation(trajector, landmark)) between perceived objects, by object id.
using RelationMarginals = std::map<std::tuple<SpatialRelation, std::string, std::string>, double>;

struct WeightedChain {
  SearchConfiguration configuration;  // id "book IN box ON table IN room1"
  double weight = 0.0;                // P(chain | target in the room)
};

class ConfigurationPrior {
 public:
  using Params = ConfigurationPriorParams;

  // P(r) for each room, then P(absent), from the rooms' q_r in [0, 1]. Throws
  // InvalidArgument for a q outside [0, 1] and InconsistentEvidence when two rooms
  // have q = 1.
  static std::vector<double> roomProbabilities(const std::vector<double>& presence);

  // The chains of one room, in depth-first order (the target IN the room first, then
  // by relation On before In and landmark order). `target` is the target's unlocated
  // object, `targetClass` its class. Throws InvalidArgument for a presence outside
  // [0, 1] or duplicate landmark ids.
  static std::vector<WeightedChain> chains(const ChainObject& target, const std::string& targetClass,
                                           const std::vector<RoomLandmark>& landmarks, const RelationPriors& priors,
                                           const RelationMarginals& marginals, const std::string& room,
                                           const Params& params = {});
  // The same for a target that may have been perceived itself (target.perceived: its
  // links to perceived landmarks are read from the marginals too; its presence is not
  // used). Relation queries ask about perceived objects (search/relation_query.h).
  static std::vector<WeightedChain> chains(const RoomLandmark& target, const std::vector<RoomLandmark>& landmarks,
                                           const RelationPriors& priors, const RelationMarginals& marginals,
                                           const std::string& room, const Params& params = {});
};

}  // namespace loci
