#include "search/configuration_prior.h"

#include <cmath>
#include <set>

#include "engine/base/error.h"

namespace loci {
namespace {

const char* relationWord(SpatialRelation r) { return r == SpatialRelation::On ? "ON" : "IN"; }

struct Parent {
  SpatialRelation relation;
  std::size_t landmark;
  double weight;
};

class ChainBuilder {
 public:
  ChainBuilder(const RoomLandmark& target, const std::vector<RoomLandmark>& landmarks, const RelationPriors& priors,
               const RelationMarginals& marginals, const std::string& room, std::size_t maxLinks)
      : target_(target.object), targetClass_(target.objectClass), targetPerceived_(target.perceived),
        landmarks_(landmarks), priors_(priors), marginals_(marginals), room_(room), maxLinks_(maxLinks) {
    for (const RoomLandmark& l : landmarks_) ++classCount_[l.objectClass];
  }

  std::vector<WeightedChain> run() {
    std::vector<ChainLink> links;
    std::vector<bool> used(landmarks_.size(), false);
    expand(links, used, 1.0);
    return std::move(out_);
  }

 private:
  // The parents of the chain's last object (the target when there are no links).
  std::vector<Parent> parents(const std::vector<ChainLink>& links, const std::vector<bool>& used) const {
    const bool isTarget = links.empty();
    const std::string& cls = isTarget ? targetClass_ : lastLandmark().objectClass;
    const bool perceived = isTarget ? targetPerceived_ : lastLandmark().perceived;
    const std::string& id = isTarget ? target_.id : links.back().landmark.id;
    std::vector<Parent> out;
    double sum = 0;
    for (SpatialRelation r : {SpatialRelation::On, SpatialRelation::In})
      for (std::size_t y = 0; y < landmarks_.size(); ++y) {
        if (used[y]) continue;
        const RoomLandmark& l = landmarks_[y];
        double w = 0;
        if (perceived && l.perceived) {
          const auto m = marginals_.find({r, id, l.object.id});
          w = m == marginals_.end() ? 0.0 : m->second;
        } else {
          const double p = r == SpatialRelation::On ? priors_.on(cls, l.objectClass) : priors_.in(cls, l.objectClass);
          w = p * l.presence / static_cast<double>(classCount_.at(l.objectClass));
        }
        if (w > 0) out.push_back({r, y, w}), sum += w;
      }
    if (sum > 1)
      for (Parent& p : out) p.weight /= sum;
    return out;
  }

  const RoomLandmark& lastLandmark() const { return landmarks_[lastIndex_.back()]; }

  void expand(std::vector<ChainLink>& links, std::vector<bool>& used, double weight) {
    std::vector<Parent> ps;
    if (links.size() < maxLinks_) ps = parents(links, used);
    double rest = 1.0;
    for (const Parent& p : ps) rest -= p.weight;
    emit(links, weight * std::max(0.0, rest));
    for (const Parent& p : ps) {
      links.push_back({p.relation, landmarks_[p.landmark].object});
      used[p.landmark] = true;
      lastIndex_.push_back(p.landmark);
      expand(links, used, weight * p.weight);
      lastIndex_.pop_back();
      used[p.landmark] = false;
      links.pop_back();
    }
  }

  void emit(const std::vector<ChainLink>& links, double weight) {
    if (!(weight > 0)) return;
    WeightedChain c;
    c.configuration.target = target_;
    c.configuration.links = links;
    std::string id = target_.id;
    for (const ChainLink& l : links) id += std::string(" ") + relationWord(l.relation) + " " + l.landmark.id;
    c.configuration.id = id + " IN " + room_;
    c.weight = weight;
    out_.push_back(std::move(c));
  }

  const ChainObject& target_;
  const std::string& targetClass_;
  bool targetPerceived_;
  const std::vector<RoomLandmark>& landmarks_;
  const RelationPriors& priors_;
  const RelationMarginals& marginals_;
  const std::string& room_;
  std::size_t maxLinks_;
  std::map<std::string, std::size_t> classCount_;
  std::vector<std::size_t> lastIndex_;
  std::vector<WeightedChain> out_;
};

}  // namespace

std::vector<double> ConfigurationPrior::roomProbabilities(const std::vector<double>& presence) {
  std::size_t certain = presence.size();
  for (std::size_t r = 0; r < presence.size(); ++r) {
    LOCI_REQUIRE(presence[r] >= 0 && presence[r] <= 1, "ConfigurationPrior: a room's presence must be in [0, 1]");
    if (presence[r] == 1) {
      if (certain != presence.size())
        throw InconsistentEvidence("ConfigurationPrior: two rooms certainly hold the one target object");
      certain = r;
    }
  }
  std::vector<double> out(presence.size() + 1, 0.0);
  if (certain != presence.size()) {
    out[certain] = 1;
    return out;
  }
  double z = 1;  // the odds of absent
  for (std::size_t r = 0; r < presence.size(); ++r) z += (out[r] = presence[r] / (1 - presence[r]));
  out.back() = 1;
  for (double& p : out) p /= z;
  return out;
}

std::vector<WeightedChain> ConfigurationPrior::chains(const ChainObject& target, const std::string& targetClass,
                                                      const std::vector<RoomLandmark>& landmarks,
                                                      const RelationPriors& priors, const RelationMarginals& marginals,
                                                      const std::string& room, const Params& params) {
  return chains(RoomLandmark{target, targetClass, 1.0, false}, landmarks, priors, marginals, room, params);
}

std::vector<WeightedChain> ConfigurationPrior::chains(const RoomLandmark& target,
                                                      const std::vector<RoomLandmark>& landmarks,
                                                      const RelationPriors& priors, const RelationMarginals& marginals,
                                                      const std::string& room, const Params& params) {
  std::set<std::string> ids{target.object.id};
  for (const RoomLandmark& l : landmarks) {
    LOCI_REQUIRE(l.presence >= 0 && l.presence <= 1,
                 "ConfigurationPrior: landmark '" + l.object.id + "' needs a presence in [0, 1]");
    LOCI_REQUIRE(ids.insert(l.object.id).second, "ConfigurationPrior: object id '" + l.object.id + "' twice");
  }
  return ChainBuilder(target, landmarks, priors, marginals, room, params.maxLinks).run();
}

}  // namespace loci
