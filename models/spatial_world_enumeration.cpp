#include "models/spatial_world_enumeration.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <string>

#include "engine/error.h"

namespace loci {
namespace {

constexpr double kNegInf = -std::numeric_limits<double>::infinity();
using Mask = std::uint64_t;

Mask bit(int i) { return Mask{1} << i; }

template <class F>
void forEach(Mask m, F&& f) {
  while (m) {
    const int i = std::countr_zero(m);
    f(i);
    m &= m - 1;
  }
}

class Enumerator {
 public:
  Enumerator(const std::vector<bool>& base, const std::vector<PerceivedRelation>& perceived,
             const SpatialWorldEnumerationParams& params)
      : n_(static_cast<int>(base.size())), base_(base), maxNodes_(params.maxNodes) {
    const std::size_t nn = base.size() * base.size();
    // Unaries: log weight of the atom true / false (no perception: 0 / 0).
    onTrue_.assign(nn, 0.0), onFalse_.assign(nn, 0.0), inTrue_.assign(nn, 0.0), inFalse_.assign(nn, 0.0);
    for (const PerceivedRelation& r : perceived) {
      if (!r.p || r.relation == SpatialRelation::OnT) continue;
      LOCI_REQUIRE(r.trajector < base.size() && r.landmark < base.size() && r.trajector != r.landmark,
                   "spatial worlds: a perceived relation names a bad object pair");
      LOCI_REQUIRE(!base[r.trajector], "spatial worlds: a base object is never a first argument");
      const double p = *r.p;
      LOCI_REQUIRE(p >= 0.0 && p <= 1.0, "spatial worlds: a perceived value lies outside [0, 1]");
      const std::size_t i = r.trajector * base.size() + r.landmark;
      auto& t = r.relation == SpatialRelation::On ? onTrue_ : inTrue_;
      auto& f = r.relation == SpatialRelation::On ? onFalse_ : inFalse_;
      t[i] = p > 0.0 ? std::log(p) : kNegInf;
      f[i] = p < 1.0 ? std::log1p(-p) : kNegInf;
    }
    p_.assign(base.size(), -1);
    q_.assign(base.size(), -1);
    in_.assign(base.size(), 0);
    l_.assign(base.size(), 0);
    bestP_ = p_, bestQ_ = q_;
    for (int i = 0; i < n_; ++i) {
      if (base[i]) placed_ |= bit(i);
      else ++m_;
    }
    on_.assign(nn, 0.0), in0_.assign(nn, 0.0), onT_.assign(nn, 0.0);
    // Candidate supports and containers: those the perception does not rule out.
    choicesP_.resize(base.size()), choicesQ_.resize(base.size()), targets_.resize(base.size());
    ub_.assign(base.size(), 0.0);
    for (int y = 0; y < n_; ++y) {
      if (base[static_cast<std::size_t>(y)]) continue;
      choicesP_[static_cast<std::size_t>(y)].push_back(-1);
      choicesQ_[static_cast<std::size_t>(y)].push_back(-1);
      double bestOn = kNegInf, in = 0.0;
      for (int p = -1; p < n_; ++p) {
        if (p == y) continue;
        if (p >= 0 && onTrue_[at(y, p)] > kNegInf) choicesP_[static_cast<std::size_t>(y)].push_back(p);
        double row = 0.0;
        for (int z = 0; z < n_; ++z)
          if (z != y) row += z == p ? onTrue_[at(y, z)] : onFalse_[at(y, z)];
        bestOn = std::max(bestOn, row);
      }
      for (int q = 0; q < n_; ++q) {
        if (q == y) continue;
        if (inTrue_[at(y, q)] > kNegInf) choicesQ_[static_cast<std::size_t>(y)].push_back(q);
        in += std::max(inTrue_[at(y, q)], inFalse_[at(y, q)]);
      }
      ub_[static_cast<std::size_t>(y)] = bestOn + in;
      for (int p : choicesP_[static_cast<std::size_t>(y)])
        for (int q : choicesQ_[static_cast<std::size_t>(y)])
          if (p >= 0 || q >= 0) targets_[static_cast<std::size_t>(y)].push_back((p >= 0 ? bit(p) : 0) | (q >= 0 ? bit(q) : 0));
      ubLeft_ += ub_[static_cast<std::size_t>(y)];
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
    // The MAP world from its forests.
    out.map = RelationValues(n);
    std::vector<Mask> in(n, 0), l(n, 0);
    std::vector<bool> done(n, false);
    for (std::size_t i = 0; i < n; ++i) done[i] = base_[i];
    for (std::size_t round = 0; round < n; ++round)
      for (std::size_t x = 0; x < n; ++x) {
        if (done[x]) continue;
        const int p = bestP_[x], q = bestQ_[x];
        if ((p >= 0 && !done[static_cast<std::size_t>(p)]) || (q >= 0 && !done[static_cast<std::size_t>(q)])) continue;
        in[x] = q < 0 ? 0 : (bit(q) | in[static_cast<std::size_t>(q)]);
        l[x] = p < 0 ? 0 : (bit(p) | l[static_cast<std::size_t>(p)]);
        forEach(in[x], [&](int c) { l[x] |= l[static_cast<std::size_t>(c)]; });
        done[x] = true;
        if (p >= 0) out.map.set(SpatialRelation::On, x, static_cast<std::size_t>(p));
        forEach(in[x], [&](int c) { out.map.set(SpatialRelation::In, x, static_cast<std::size_t>(c)); });
        forEach(l[x], [&](int z) { out.map.set(SpatialRelation::OnT, x, static_cast<std::size_t>(z)); });
      }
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
      const std::size_t yi = static_cast<std::size_t>(y);
      for (int p : choicesP_[yi]) {
        if (p >= 0 && !(placed_ & bit(p))) continue;
        for (int q : choicesQ_[yi]) {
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
    const Mask in = q < 0 ? 0 : (bit(q) | in_[static_cast<std::size_t>(q)]);
    Mask l = p < 0 ? 0 : (bit(p) | l_[static_cast<std::size_t>(p)]);
    forEach(in, [&](int c) { l |= l_[static_cast<std::size_t>(c)]; });
    // (8): whatever contains something y rests on contains y.
    bool ok = true;
    forEach(l, [&](int z) { ok = ok && (in_[static_cast<std::size_t>(z)] & ~in) == 0; });
    if (!ok) return;
    // (13): L(y) is a chain: of two members, one rests on the other.
    forEach(l, [&](int a) {
      if (!ok) return;
      const Mask others = l & ~bit(a) & ~l_[static_cast<std::size_t>(a)];
      forEach(others, [&](int b) { ok = ok && (l_[static_cast<std::size_t>(b)] & bit(a)) != 0; });
    });
    if (!ok) return;
    double wy = 0.0;
    for (int z = 0; z < n_; ++z) {
      if (z == y) continue;
      const std::size_t i = at(y, z);
      wy += (z == p ? onTrue_[i] : onFalse_[i]) + ((in & bit(z)) ? inTrue_[i] : inFalse_[i]);
    }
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
    const double ubRest = ubLeft_ - ub_[yi];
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
    ubLeft_ += ub_[yi];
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
      forEach(in_[yi], [&](int c) { in0_[at(y, c)] += e; });
      forEach(l_[yi], [&](int z) { onT_[at(y, z)] += e; });
    }
  }

  [[noreturn]] void tooLarge() const {
    std::ostringstream os;
    os << "spatial worlds: more than " << maxNodes_ << " placements (" << n_ << " objects)";
    throw ModelTooLarge(os.str());
  }

  int n_ = 0, m_ = 0;
  const std::vector<bool>& base_;
  double maxNodes_;
  std::vector<double> onTrue_, onFalse_, inTrue_, inFalse_;
  std::vector<int> p_, q_, bestP_, bestQ_;
  std::vector<Mask> in_, l_;
  std::vector<Step> steps_;
  Mask placed_ = 0;
  std::vector<double> on_, in0_, onT_;
  std::vector<std::vector<int>> choicesP_, choicesQ_;
  std::vector<std::vector<Mask>> targets_;  // the target sets of each object's choices
  std::vector<double> ub_;  // upper bound of each object's log weight
  double ubLeft_ = 0.0;     // sum of ub_ over the unplaced objects
  double logPrune_ = kNegInf, pruneRef_ = kNegInf, logChoices_ = 0.0, dropped_ = kNegInf;
  double z_ = 0.0, offset_ = kNegInf, bestW_ = kNegInf;
  double worlds_ = 0, nodes_ = 0;
};

}  // namespace

double SpatialWorlds::marginal(SpatialRelation r, std::size_t x, std::size_t y) const {
  const std::size_t i = x * n + y;
  switch (r) {
    case SpatialRelation::On: return on.at(i);
    case SpatialRelation::In: return in.at(i);
    case SpatialRelation::OnT: return onT.at(i);
  }
  return 0.0;
}

SpatialWorlds SpatialWorldEnumeration::run(const std::vector<bool>& base, const std::vector<PerceivedRelation>& perceived,
                                           const Params& p) {
  LOCI_REQUIRE(base.size() <= 64, "spatial worlds: at most 64 objects");
  LOCI_REQUIRE(p.pruneBelow >= 0.0 && p.pruneBelow < 1.0, "spatial worlds: pruneBelow must be in [0, 1)");
  Enumerator e(base, perceived, p);
  e.run();
  SpatialWorlds out = e.result();
  if (out.worlds == 0 || out.on.empty())
    throw InconsistentEvidence("spatial worlds: no world satisfying the axioms has nonzero probability");
  return out;
}

}  // namespace loci
