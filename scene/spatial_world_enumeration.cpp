#include "scene/spatial_world_enumeration.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "engine/base/error.h"
#include "scene/spatial_components.h"
#include "scene/spatial_forest.h"

namespace loci {
namespace {

constexpr double kNegInf = -std::numeric_limits<double>::infinity();
using Sets = ObjectSets;
using Word = ObjectSets::Word;

class Enumerator {
 public:
  Enumerator(const std::vector<bool>& base, const std::vector<PerceivedRelation>& perceived,
             const SpatialWorldEnumerationParams& params)
      : forest_(base, perceived, params.unlisted), n_(forest_.size()), m_(forest_.nonBase()), w_(forest_.words()),
        maxNodes_(params.maxNodes), in_(forest_.sets()), l_(forest_.sets()), placed_(1, w_),
        before_(static_cast<std::size_t>(m_) + 1, w_), marginals_(forest_.zeroMarginals()) {
    p_.assign(base.size(), -1);
    q_.assign(base.size(), -1);
    bestP_ = p_, bestQ_ = q_;
    onSlot_.assign(base.size(), -1);
    choices_.resize(base.size());
    for (int i = 0; i < n_; ++i) {
      if (forest_.isBase(i)) {
        Sets::add(placed_[0], i);
        continue;
      }
      ubLeft_ += forest_.upperBound(i);
      for (int p : forest_.supports(i))
        for (int q : forest_.containers(i))
          if (p >= 0 || q >= 0) choices_[static_cast<std::size_t>(i)].push_back({p, q});
    }
    if (params.pruneBelow > 0.0) {
      logPrune_ = std::log(params.pruneBelow);
      pruneRef_ = params.knownLogWeight;
      logChoices_ = 2.0 * std::log(static_cast<double>(n_));
    }
  }

  void run() { dfs(0, 0.0); }

  SpatialWorlds result() const {
    SpatialWorlds out;
    out.n = static_cast<std::size_t>(n_);
    out.nodes = nodes_;
    if (!(z_ > 0.0)) return out;  // no world: the caller reports Z = 0
    out.worlds = worlds_;
    out.logZ = offset_ + std::log(z_);
    out.droppedMass = dropped_ == kNegInf ? 0.0 : std::exp(dropped_ - out.logZ);
    out.mapLogScore = bestW_;
    out.rows = marginals_.rows;
    for (auto& row : out.rows)
      for (auto& e : row) e.on /= z_, e.in /= z_, e.onT /= z_;
    // The MAP world from its forests, objects placed once their targets are.
    ObjectSets in = forest_.sets(), l = forest_.sets(), done(1, w_);
    for (int i = 0; i < n_; ++i)
      if (forest_.isBase(i)) Sets::add(done[0], i);
    auto isDone = [&](int t) { return t < 0 || Sets::has(done[0], t); };
    for (int round = 0; round < n_; ++round)
      for (int x = 0; x < n_; ++x) {
        const std::size_t xi = static_cast<std::size_t>(x);
        if (Sets::has(done[0], x) || !isDone(bestP_[xi]) || !isDone(bestQ_[xi])) continue;
        forest_.place(x, bestP_[xi], bestQ_[xi], in, l, in[xi], l[xi]);
        Sets::add(done[0], x);
      }
    out.map = forest_.world(bestP_, in, l);
    return out;
  }

 private:
  struct Choice {
    int p, q;
  };

  bool isPlaced(int t) const { return t < 0 || Sets::has(placed_[0], t); }

  void dfs(int depth, double w) {
    if (depth == m_) {
      leaf(w);
      return;
    }
    for (int y = 0; y < n_; ++y) {
      if (Sets::has(placed_[0], y)) continue;
      // Canonical order: if a larger object was placed while y waited, y must not have
      // been placeable then (its targets not all placed before that step).
      const Word* waited = nullptr;
      for (int t = depth - 1; t >= 0; --t)
        if (steps_[static_cast<std::size_t>(t)] > y) {
          waited = before_[static_cast<std::size_t>(t)];
          break;
        }
      for (const Choice& c : choices_[static_cast<std::size_t>(y)]) {
        if (!isPlaced(c.p) || !isPlaced(c.q)) continue;
        if (waited && (c.p < 0 || Sets::has(waited, c.p)) && (c.q < 0 || Sets::has(waited, c.q))) continue;
        if (++nodes_ > maxNodes_ && maxNodes_ > 0) tooLarge();
        place(depth, y, c.p, c.q, w);
      }
    }
  }

  void place(int depth, int y, int p, int q, double w) {
    const std::size_t yi = static_cast<std::size_t>(y);
    // y is unplaced, so its rows are free to take the candidate sets.
    if (!forest_.place(y, p, q, in_, l_, in_[yi], l_[yi])) return;
    const double wy = forest_.rowWeight(y, p, in_[yi]);
    if (wy == kNegInf) return;
    // Canonical order, looking ahead: every smaller object still waiting must keep a
    // choice with a target not placed yet, or it could have come before y.
    for (int z = 0; z < y; ++z) {
      if (Sets::has(placed_[0], z)) continue;
      bool later = false;
      for (const Choice& c : choices_[static_cast<std::size_t>(z)])
        if (!isPlaced(c.p) || !isPlaced(c.q)) {
          later = true;
          break;
        }
      if (!later) return;
    }
    const double ubRest = ubLeft_ - forest_.upperBound(y);
    if (logPrune_ > kNegInf) {
      const double ref = std::max(pruneRef_, bestW_);
      const double bound = w + wy + ubRest + static_cast<double>(m_ - depth - 1) * logChoices_;
      if (ref > kNegInf && bound < ref + logPrune_) {
        dropped_ = dropped_ == kNegInf ? bound : std::max(dropped_, bound) + std::log1p(std::exp(-std::abs(dropped_ - bound)));
        return;
      }
    }
    p_[yi] = p, q_[yi] = q;
    onSlot_[yi] = p >= 0 ? forest_.slot(y, p) : -1;
    Sets::copy(before_[static_cast<std::size_t>(depth)], placed_[0], w_);
    steps_.push_back(y);
    Sets::add(placed_[0], y);
    ubLeft_ = ubRest;
    dfs(depth + 1, w + wy);
    ubLeft_ += forest_.upperBound(y);
    Sets::remove(placed_[0], y);
    steps_.pop_back();
  }

  void leaf(double w) {
    worlds_ += 1;
    if (w > offset_) {  // keep every term <= 1: rescale the sums to the new largest weight
      const double f = offset_ == kNegInf ? 0.0 : std::exp(offset_ - w);
      z_ *= f;
      for (auto& row : marginals_.rows)
        for (auto& e : row) e.on *= f, e.in *= f, e.onT *= f;
      offset_ = w;
    }
    if (w > bestW_) {
      bestW_ = w;
      bestP_ = p_, bestQ_ = q_;
    }
    const double e = std::exp(w - offset_);
    z_ += e;
    for (int y = 0; y < n_; ++y) {
      if (forest_.isBase(y)) continue;
      const std::size_t yi = static_cast<std::size_t>(y);
      auto& row = marginals_.rows[yi];
      if (onSlot_[yi] >= 0) row[static_cast<std::size_t>(onSlot_[yi])].on += e;
      Sets::forEach(in_[yi], w_, [&](int c) { row[static_cast<std::size_t>(forest_.slot(y, c))].in += e; });
      Sets::forEach(l_[yi], w_, [&](int z) { row[static_cast<std::size_t>(forest_.slot(y, z))].onT += e; });
    }
  }

  [[noreturn]] void tooLarge() const {
    std::ostringstream os;
    os << "spatial worlds: more than " << maxNodes_ << " placements (" << n_ << " objects)";
    throw ModelTooLarge(os.str());
  }

  SpatialForest forest_;
  int n_ = 0, m_ = 0;
  std::size_t w_ = 1;
  double maxNodes_;
  std::vector<int> p_, q_, bestP_, bestQ_, onSlot_;
  ObjectSets in_, l_, placed_, before_;  // before_[t]: the placed objects before step t
  std::vector<int> steps_;
  SpatialMarginals marginals_;                // unnormalised sums, relative to offset_
  std::vector<std::vector<Choice>> choices_;  // each object's (support, container) pairs
  double ubLeft_ = 0.0;  // sum of the upper bounds of the unplaced objects' weights
  double logPrune_ = kNegInf, pruneRef_ = kNegInf, logChoices_ = 0.0, dropped_ = kNegInf;
  double z_ = 0.0, offset_ = kNegInf, bestW_ = kNegInf;
  double worlds_ = 0, nodes_ = 0;
};

}  // namespace

namespace {

// The components' results as one, in the global numbering.
SpatialWorlds byComponents(const std::vector<bool>& base, const std::vector<PerceivedRelation>& perceived,
                           const SpatialWorldEnumerationParams& p) {
  SpatialWorlds out;
  out.n = base.size();
  out.rows.resize(base.size());
  out.map = RelationValues(base.size());
  out.worlds = 1;
  SpatialWorldEnumerationParams local = p;
  for (const SpatialComponent& c : spatialComponents(base, perceived)) {
    if (p.maxNodes > 0) local.maxNodes = std::max(1.0, p.maxNodes - out.nodes);
    Enumerator e(c.base, c.perceived, local);
    e.run();
    const SpatialWorlds w = e.result();
    out.nodes += w.nodes;
    out.worlds *= w.worlds;
    if (w.worlds == 0) return out;
    out.logZ += w.logZ;
    out.mapLogScore += w.mapLogScore;
    for (std::size_t x = 0; x < c.objects.size(); ++x) {
      auto& row = out.rows[c.objects[x]];
      for (SpatialMarginals::Entry e2 : w.rows[x]) {
        e2.landmark = static_cast<std::uint32_t>(c.objects[e2.landmark]);
        row.push_back(e2);
      }
      for (const RelationValues::Entry& t : w.map.row(x))
        for (SpatialRelation r : {SpatialRelation::On, SpatialRelation::In, SpatialRelation::OnT})
          if (t.has(r)) out.map.set(r, c.objects[x], c.objects[t.landmark]);
    }
  }
  return out;
}

}  // namespace

SpatialWorlds SpatialWorldEnumeration::run(const std::vector<bool>& base, const std::vector<PerceivedRelation>& perceived,
                                           const Params& p) {
  LOCI_REQUIRE(p.pruneBelow >= 0.0 && p.pruneBelow < 1.0, "spatial worlds: pruneBelow must be in [0, 1)");
  SpatialWorlds out;
  if (p.byComponents && p.unlisted == UnlistedPairs::Zero && p.pruneBelow == 0.0) {
    out = byComponents(base, perceived, p);
  } else {
    Enumerator e(base, perceived, p);
    e.run();
    out = e.result();
  }
  if (out.worlds == 0)
    throw InconsistentEvidence("spatial worlds: no world satisfying the axioms has nonzero probability");
  return out;
}

}  // namespace loci
