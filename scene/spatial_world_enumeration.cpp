#include "scene/spatial_world_enumeration.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>

#include "engine/base/error.h"
#include "scene/spatial_forest.h"

namespace loci {
namespace {

constexpr double kNegInf = -std::numeric_limits<double>::infinity();
using Mask = SpatialForest::Mask;

Mask bit(int i) { return SpatialForest::bit(i); }

class Enumerator {
 public:
  Enumerator(const std::vector<bool>& base, const std::vector<PerceivedRelation>& perceived,
             const SpatialWorldEnumerationParams& params)
      : forest_(base, perceived), n_(forest_.size()), m_(forest_.nonBase()), base_(base), maxNodes_(params.maxNodes) {
    const std::size_t nn = base.size() * base.size();
    p_.assign(base.size(), -1);
    q_.assign(base.size(), -1);
    in_.assign(base.size(), 0);
    l_.assign(base.size(), 0);
    bestP_ = p_, bestQ_ = q_;
    targets_.resize(base.size());
    for (int i = 0; i < n_; ++i) {
      if (base[static_cast<std::size_t>(i)]) {
        placed_ |= bit(i);
        continue;
      }
      ubLeft_ += forest_.upperBound(i);
      for (int p : forest_.supports(i))
        for (int q : forest_.containers(i))
          if (p >= 0 || q >= 0) targets_[static_cast<std::size_t>(i)].push_back((p >= 0 ? bit(p) : 0) | (q >= 0 ? bit(q) : 0));
    }
    on_.assign(nn, 0.0), in0_.assign(nn, 0.0), onT_.assign(nn, 0.0);
    if (params.pruneBelow > 0.0) {
      logPrune_ = std::log(params.pruneBelow);
      pruneRef_ = params.knownLogWeight;
      logChoices_ = 2.0 * std::log(static_cast<double>(n_));
    }
  }

  void run() { dfs(0, 0.0); }

  SpatialWorlds result() const {
    SpatialWorlds out;
    const std::size_t n = base_.size();
    out.n = n;
    out.worlds = worlds_;
    out.nodes = nodes_;
    if (!(z_ > 0.0)) return out;  // the caller reports Z = 0
    out.logZ = offset_ + std::log(z_);
    out.droppedMass = dropped_ == kNegInf ? 0.0 : std::exp(dropped_ - out.logZ);
    out.mapLogScore = bestW_;
    out.on.resize(n * n), out.in.resize(n * n), out.onT.resize(n * n);
    for (std::size_t i = 0; i < n * n; ++i) {
      out.on[i] = on_[i] / z_;
      out.in[i] = in0_[i] / z_;
      out.onT[i] = onT_[i] / z_;
    }
    // The MAP world from its forests, objects placed once their targets are.
    std::vector<Mask> in(n, 0), l(n, 0);
    Mask done = 0;
    for (int i = 0; i < n_; ++i)
      if (base_[static_cast<std::size_t>(i)]) done |= bit(i);
    for (int round = 0; round < n_; ++round)
      for (int x = 0; x < n_; ++x) {
        if (done & bit(x)) continue;
        const int p = bestP_[static_cast<std::size_t>(x)], q = bestQ_[static_cast<std::size_t>(x)];
        if ((p >= 0 && !(done & bit(p))) || (q >= 0 && !(done & bit(q)))) continue;
        forest_.place(x, p, q, in, l, in[static_cast<std::size_t>(x)], l[static_cast<std::size_t>(x)]);
        done |= bit(x);
      }
    out.map = forest_.world(bestP_, in, l);
    return out;
  }

 private:
  struct Step {
    int object;
    Mask before;
  };

  std::size_t at(int x, int y) const { return static_cast<std::size_t>(x) * base_.size() + static_cast<std::size_t>(y); }

  void dfs(int depth, double w) {
    if (depth == m_) {
      leaf(w);
      return;
    }
    for (int y = 0; y < n_; ++y) {
      if (placed_ & bit(y)) continue;
      // Canonical order: if a larger object was placed while y waited, y must not have
      // been placeable then (its targets not all placed before that step).
      bool constrained = false;
      Mask waited = 0;
      for (int t = depth - 1; t >= 0; --t)
        if (steps_[static_cast<std::size_t>(t)].object > y) {
          constrained = true;
          waited = steps_[static_cast<std::size_t>(t)].before;
          break;
        }
      for (int p : forest_.supports(y)) {
        if (p >= 0 && !(placed_ & bit(p))) continue;
        for (int q : forest_.containers(y)) {
          if (q >= 0 && !(placed_ & bit(q))) continue;
          if (p < 0 && q < 0) continue;  // (11)
          const Mask targets = (p >= 0 ? bit(p) : 0) | (q >= 0 ? bit(q) : 0);
          if (constrained && !(targets & ~waited)) continue;
          if (++nodes_ > maxNodes_ && maxNodes_ > 0) tooLarge();
          place(depth, y, p, q, w);
        }
      }
    }
  }

  void place(int depth, int y, int p, int q, double w) {
    Mask in = 0, l = 0;
    if (!forest_.place(y, p, q, in_, l_, in, l)) return;
    const double wy = forest_.rowWeight(y, p, in);
    if (wy == kNegInf) return;
    const std::size_t yi = static_cast<std::size_t>(y);
    // Canonical order, looking ahead: every smaller object still waiting must keep a
    // choice with a target not placed yet, or it could have come before y.
    for (int z = 0; z < y; ++z) {
      if ((placed_ & bit(z)) || base_[static_cast<std::size_t>(z)]) continue;
      bool later = false;
      for (Mask t : targets_[static_cast<std::size_t>(z)])
        if (t & ~placed_) {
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
    p_[yi] = p, q_[yi] = q, in_[yi] = in, l_[yi] = l;
    steps_.push_back({y, placed_});
    placed_ |= bit(y);
    ubLeft_ = ubRest;
    dfs(depth + 1, w + wy);
    ubLeft_ += forest_.upperBound(y);
    placed_ &= ~bit(y);
    steps_.pop_back();
    in_[yi] = 0, l_[yi] = 0;
  }

  void leaf(double w) {
    worlds_ += 1;
    if (w > offset_) {  // keep every term <= 1: rescale the sums to the new largest weight
      const double f = offset_ == kNegInf ? 0.0 : std::exp(offset_ - w);
      z_ *= f;
      for (auto* v : {&on_, &in0_, &onT_})
        for (double& x : *v) x *= f;
      offset_ = w;
    }
    if (w > bestW_) {
      bestW_ = w;
      bestP_ = p_, bestQ_ = q_;
    }
    const double e = std::exp(w - offset_);
    z_ += e;
    for (int y = 0; y < n_; ++y) {
      if (base_[static_cast<std::size_t>(y)]) continue;
      const std::size_t yi = static_cast<std::size_t>(y);
      if (p_[yi] >= 0) on_[at(y, p_[yi])] += e;
      SpatialForest::forEachBit(in_[yi], [&](int c) { in0_[at(y, c)] += e; });
      SpatialForest::forEachBit(l_[yi], [&](int z) { onT_[at(y, z)] += e; });
    }
  }

  [[noreturn]] void tooLarge() const {
    std::ostringstream os;
    os << "spatial worlds: more than " << maxNodes_ << " placements (" << n_ << " objects)";
    throw ModelTooLarge(os.str());
  }

  SpatialForest forest_;
  int n_ = 0, m_ = 0;
  const std::vector<bool>& base_;
  double maxNodes_;
  std::vector<int> p_, q_, bestP_, bestQ_;
  std::vector<Mask> in_, l_;
  std::vector<Step> steps_;
  Mask placed_ = 0;
  std::vector<double> on_, in0_, onT_;
  std::vector<std::vector<Mask>> targets_;  // the target sets of each object's choices
  double ubLeft_ = 0.0;  // sum of the upper bounds of the unplaced objects' weights
  double logPrune_ = kNegInf, pruneRef_ = kNegInf, logChoices_ = 0.0, dropped_ = kNegInf;
  double z_ = 0.0, offset_ = kNegInf, bestW_ = kNegInf;
  double worlds_ = 0, nodes_ = 0;
};

}  // namespace


SpatialWorlds SpatialWorldEnumeration::run(const std::vector<bool>& base, const std::vector<PerceivedRelation>& perceived,
                                           const Params& p) {
  LOCI_REQUIRE(p.pruneBelow >= 0.0 && p.pruneBelow < 1.0, "spatial worlds: pruneBelow must be in [0, 1)");
  Enumerator e(base, perceived, p);
  e.run();
  SpatialWorlds out = e.result();
  if (out.worlds == 0 || out.on.empty())
    throw InconsistentEvidence("spatial worlds: no world satisfying the axioms has nonzero probability");
  return out;
}

}  // namespace loci
