#include "search/strategy_actions.h"

#include <algorithm>
#include <map>
#include <sstream>

#include "engine/base/error.h"

namespace loci {
namespace {

struct Costs {
  double success, failure;
};

class RoomActionBuilder {
 public:
  RoomActionBuilder(const StrategyEvaluator& evaluator, const Eigen::Vector2d& entry, double explorationCost)
      : evaluator_(evaluator), entry_(entry), exploration_(explorationCost) {}

  RoomActions build(std::size_t room, const std::vector<std::pair<std::size_t, const SearchConfiguration*>>& configs,
                    std::size_t firstAction) {
    std::vector<CellDensity> direct;
    for (const auto& [index, c] : configs) direct.push_back(evaluator_.densities().chain(c->target, c->links).cells);
    RoomActions out;
    for (const auto& [index, c] : configs)
      for (SearchStrategy& s : SearchStrategy::allFor(*c)) {
        DerivedAction d{s, evaluator_.evaluate(s, entry_), room, exploration_};
        search::Action a;
        a.id = s.id;
        a.room = room;
        a.costSuccess = d.evaluation.costSuccess + exploration_;
        a.costFailure = d.evaluation.costFailure + exploration_;
        for (std::size_t k = 0; k < configs.size(); ++k) {
          // Its own configuration: the evaluation's detection (the target step searches
          // the chain's density given the landmarks found); others: their direct density.
          const double p =
              configs[k].second->id == s.configuration.id ? d.evaluation.detection : d.evaluation.detect(direct[k]);
          if (p > 0) a.detect.push_back({configs[k].first, std::min(1.0, p)});
        }
        std::sort(a.detect.begin(), a.detect.end(),
                  [](const search::Detection& x, const search::Detection& y) { return x.configuration < y.configuration; });
        out.actions.push_back(std::move(a));
        out.derived.push_back(std::move(d));
      }
    for (std::size_t b = 0; b < out.actions.size(); ++b)
      for (std::size_t a = 0; a < out.actions.size(); ++a)
        if (a != b) addAfterFailed(out, a, b, firstAction);
    return out;
  }

 private:
  // b's costs (without exploration) once a has failed.
  void addAfterFailed(RoomActions& out, std::size_t a, std::size_t b, std::size_t firstAction) {
    const DerivedAction& da = out.derived[a];
    const DerivedAction& db = out.derived[b];
    Costs c{db.evaluation.costSuccess, db.evaluation.costFailure};
    SearchStrategy located = db.strategy;
    double w = 1.0;
    std::ostringstream key;
    key << b;
    for (std::size_t i = 0; i + 1 < da.evaluation.steps.size(); ++i) {
      const StepEvaluation& step = da.evaluation.steps[i];
      auto& first = located.searchFirst;
      const auto l = std::find_if(first.begin(), first.end(), [&](std::size_t link) {
        return located.configuration.links[link].landmark.id == step.object;
      });
      if (l == first.end()) continue;
      ChainObject& landmark = located.configuration.links[*l].landmark;
      landmark.located = true;
      landmark.pose = step.assumedPose;
      first.erase(l);
      w = std::min(w, da.evaluation.foundOnFailure[i].probabilityGivenFailure);
      key << "|" << step.object << "@" << step.assumedPose->position.transpose();
    }
    if (located.searchFirst.size() < db.strategy.searchFirst.size()) {
      auto it = reduced_.find(key.str());
      if (it == reduced_.end()) it = reduced_.emplace(key.str(), evaluator_.evaluate(located, entry_)).first;
      c.success = w * it->second.costSuccess + (1 - w) * c.success;
      c.failure = w * it->second.costFailure + (1 - w) * c.failure;
    }
    search::Action& ab = out.actions[b];
    if (c.success < ab.costSuccess || c.failure < ab.costFailure)
      ab.afterFailed.push_back({firstAction + a, c.success, c.failure});
  }

  const StrategyEvaluator& evaluator_;
  Eigen::Vector2d entry_;
  double exploration_;
  std::map<std::string, StrategyEvaluation> reduced_;
};

}  // namespace

RoomActions roomActions(const StrategyEvaluator& evaluator, const Eigen::Vector2d& entry, std::size_t room,
                        double explorationCost,
                        const std::vector<std::pair<std::size_t, const SearchConfiguration*>>& configurations,
                        std::size_t firstAction) {
  LOCI_REQUIRE(explorationCost >= 0, "roomActions: the exploration cost must be >= 0");
  return RoomActionBuilder(evaluator, entry, explorationCost).build(room, configurations, firstAction);
}

}  // namespace loci
