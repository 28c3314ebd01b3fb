#include "search/problem_derivation.h"

#include <algorithm>
#include <map>
#include <set>

#include "engine/base/error.h"
#include "engine/base/json_file.h"
#include "search/room_landmarks.h"
#include "search/strategy_actions.h"

namespace loci {
namespace {

using search::ProblemData;

bool fits(const ChainObject& o, const SearchRegion& region) {
  try {
    o.positionsIn(region);
    return true;
  } catch (const InvalidArgument&) {
    return false;
  }
}

class Deriver {
 public:
  Deriver(const ConceptualMap& map, const ObjectPrototypes& prototypes, const std::string& target,
          const ProblemDerivationParams& params)
      : map_(map), knowledge_(map.knowledge()), prototypes_(prototypes), target_(target), params_(params) {
    LOCI_REQUIRE(knowledge_.findObjectClass(target) != nullptr,
                 "search problem: the knowledge has no object-class model for the target '" + target + "'");
    LOCI_REQUIRE(prototypes.has(target), "search problem: no object prototype of the target class '" + target + "'");
    LOCI_REQUIRE(params.cellSize > 0, "search problem: the cell size must be > 0");
  }

  DerivedProblem run(const std::vector<PerceivedRoom>& scenes) {
    const std::map<AreaId, const PerceivedRoom*> byArea = perceivedRoomsByArea(map_, scenes);
    std::map<AreaId, Scene> shapes;
    for (const auto& [a, s] : byArea) shapes.emplace(a, s->scene);
    const MapRooms rooms(map_, shapes, params_.rooms);
    const ChainObject target = prototypes_.object(target_, target_);
    std::vector<double> presence;
    for (const SearchRoom& r : rooms.rooms()) {
      DerivedRoom d(r);
      d.perceived = r.area && byArea.count(*r.area);
      d.targetPresence = presenceOf(r, target_);
      if (d.targetPresence > 0 && !fits(target, r.region)) {
        notes_.push_back("the target does not fit in " + r.id + ": left out");
        d.targetPresence = 0;
      }
      presence.push_back(d.targetPresence);
      rooms_.push_back(std::move(d));
    }
    const std::vector<double> roomP = ConfigurationPrior::roomProbabilities(presence);
    ProblemData data;
    data.target = target_;
    data.absent = roomP.back();
    data.stopThreshold = params_.stopThreshold;
    for (std::size_t r = 0; r < rooms_.size(); ++r) {
      data.rooms.push_back(rooms_[r].room.id);
      if (roomP[r] > 0) addConfigurations(r, roomP[r], target, byArea, data);
    }
    for (std::size_t r = 0; r < rooms_.size(); ++r) evaluators_.push_back(evaluator(r));
    for (std::size_t r = 0; r < rooms_.size(); ++r) addActions(r, data);
    data.travel = rooms.travel();
    data.start = rooms_[startRoom(rooms)].room.id;
    data.futureCost = futureCost(data);
    return DerivedProblem{search::Problem(std::move(data)), target_,           knowledge_.categories(),
                          std::move(rooms_),                std::move(evaluators_), std::move(configurations_),
                          std::move(actions_),              std::move(notes_)};
  }

 private:
  // P(at least one object of the class in the room).
  double presenceOf(const SearchRoom& r, const std::string& cls) const {
    return r.area ? map_.presence(*r.area, cls) : presenceUnderBelief(knowledge_, r.categoryBelief, cls);
  }

  std::vector<RoomLandmark> classLandmarks(const DerivedRoom& d) {
    std::vector<RoomLandmark> out;
    for (const std::string& cls : RoomLandmarks::classesFor(knowledge_.relations(), target_, params_.prior.maxLinks)) {
      if (!prototypes_.has(cls)) {
        note("landmark class '" + cls + "' has no object prototype: left out");
        continue;
      }
      if (knowledge_.findObjectClass(cls) == nullptr) {
        note("landmark class '" + cls + "' has no object-class model (no presence): left out");
        continue;
      }
      RoomLandmark l{prototypes_.object(cls, cls), cls, presenceOf(d.room, cls), false};
      if (!fits(l.object, d.room.region)) {
        note("a " + cls + " does not fit in " + d.room.id + ": left out there");
        continue;
      }
      out.push_back(std::move(l));
    }
    return out;
  }

  void addConfigurations(std::size_t r, double roomP, const ChainObject& target,
                         const std::map<AreaId, const PerceivedRoom*>& byArea, ProblemData& data) {
    DerivedRoom& d = rooms_[r];
    std::vector<RoomLandmark> landmarks;
    RelationMarginals marginals;
    if (d.perceived) {
      const PerceivedRoom& s = *byArea.at(*d.room.area);
      landmarks = RoomLandmarks::perceived(s.scene, target_);
      marginals = RoomLandmarks::marginals(s, params_.scene);
    } else {
      landmarks = classLandmarks(d);
    }
    for (const RoomLandmark& l : landmarks) d.landmarks.push_back(l.object.id);
    for (WeightedChain& c : ConfigurationPrior::chains(target, target_, landmarks, knowledge_.relations(), marginals,
                                                       d.room.id, params_.prior)) {
      const double p = roomP * c.weight;
      if (!(p > 0)) continue;
      data.configurations.push_back({c.configuration.id, r, p});
      configurations_.push_back({std::move(c.configuration), r, c.weight});
    }
  }

  StrategyEvaluator evaluator(std::size_t r) const {
    const SearchRegion& region = rooms_[r].room.region;
    ViewSamplerParams v = params_.views;
    v.seed += r;
    return StrategyEvaluator(region, region.grid(params_.cellSize), ViewSampler(v).sample(region), params_.evaluator);
  }

  void addActions(std::size_t r, ProblemData& data) {
    std::vector<std::pair<std::size_t, const SearchConfiguration*>> configs;
    for (std::size_t c = 0; c < configurations_.size(); ++c)
      if (configurations_[c].room == r) configs.emplace_back(c, &configurations_[c].configuration);
    if (configs.empty()) return;
    const double exploration = rooms_[r].room.placeholder() ? params_.explorationCost : 0.0;
    RoomActions a = roomActions(evaluators_[r], rooms_[r].room.entry, r, exploration, configs, data.actions.size());
    for (auto& x : a.actions) data.actions.push_back(std::move(x));
    for (auto& x : a.derived) actions_.push_back(std::move(x));
  }

  std::size_t startRoom(const MapRooms& rooms) const {
    if (params_.start.empty()) {
      for (const Place& p : map_.state().instance().places())
        if (const auto a = map_.state().segmentation().areaOf(p.id)) return *rooms.findArea(*a);
      throw InvalidArgument("search problem: the map has no area to start in");
    }
    if (const auto r = rooms.find(params_.start)) return *r;
    const auto a = MapRooms::resolveArea(map_, params_.start);
    LOCI_REQUIRE(a.has_value(), "search problem: no room or place '" + params_.start + "' to start from");
    return *rooms.findArea(*a);
  }

  // The cost of reaching and sweeping every room with actions once.
  static double futureCost(const ProblemData& data) {
    ProblemData shape = data;
    const search::Problem p(std::move(shape));
    double sum = 0;
    for (std::size_t r = 0; r < p.numRooms(); ++r) {
      if (p.actionsIn(r).empty()) continue;
      const std::string sweep = data.target + " IN " + data.rooms[r] + " | direct";
      double cost = 0;
      for (std::size_t a : p.actionsIn(r)) cost = std::max(cost, p.action(a).costFailure);
      if (const auto a = p.findAction(sweep)) cost = p.action(*a).costFailure;
      sum += p.travelCost(p.startPlace(), r) + cost;
    }
    return sum;
  }

  void note(const std::string& n) {
    if (std::find(notes_.begin(), notes_.end(), n) == notes_.end()) notes_.push_back(n);
  }

  const ConceptualMap& map_;
  const DefaultKnowledge& knowledge_;
  const ObjectPrototypes& prototypes_;
  std::string target_;
  const ProblemDerivationParams& params_;
  std::vector<DerivedRoom> rooms_;
  std::vector<StrategyEvaluator> evaluators_;
  std::vector<DerivedConfiguration> configurations_;
  std::vector<DerivedAction> actions_;
  std::vector<std::string> notes_;
};

}  // namespace

DerivedProblem ProblemDerivation::derive(const ConceptualMap& map, const ObjectPrototypes& prototypes,
                                         const std::string& targetClass, const std::vector<PerceivedRoom>& scenes,
                                         const Params& params) {
  return Deriver(map, prototypes, targetClass, params).run(scenes);
}

}  // namespace loci
