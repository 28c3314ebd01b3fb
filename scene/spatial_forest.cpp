#include "scene/spatial_forest.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/base/error.h"

namespace loci {
namespace {

constexpr double kNegInf = -std::numeric_limits<double>::infinity();
using Sets = ObjectSets;

// The position of z in v[1..] (v[0] is -1, "none"), or 0 when absent.
std::size_t findAfterNone(const std::vector<int>& v, int z) {
  const auto it = std::lower_bound(v.begin() + 1, v.end(), z);
  return it != v.end() && *it == z ? static_cast<std::size_t>(it - v.begin()) : 0;
}

}  // namespace

double SpatialMarginals::marginal(SpatialRelation r, std::size_t x, std::size_t y) const {
  LOCI_REQUIRE(x < n && y < n, "SpatialMarginals: object index out of range");
  if (x >= rows.size()) return 0.0;
  const auto& row = rows[x];
  const auto it = std::lower_bound(row.begin(), row.end(), y, [](const Entry& e, std::size_t v) { return e.landmark < v; });
  if (it == row.end() || it->landmark != y) return 0.0;
  switch (r) {
    case SpatialRelation::On: return it->on;
    case SpatialRelation::In: return it->in;
    case SpatialRelation::OnT: return it->onT;
  }
  return 0.0;
}

SpatialForest::SpatialForest(const std::vector<bool>& base, const std::vector<PerceivedRelation>& perceived,
                             UnlistedPairs unlisted)
    : n_(static_cast<int>(base.size())), words_(ObjectSets::wordsFor(base.size())), base_(base), rows_(base.size()) {
  LOCI_REQUIRE(base.size() < (std::size_t{1} << 31), "spatial worlds: too many objects");
  std::vector<std::vector<PerceivedRelation>> byTrajector(base.size());
  if (unlisted == UnlistedPairs::Unperceived)
    for (std::size_t y = 0; y < base.size(); ++y)
      for (std::size_t z = 0; z < base.size() && !base[y]; ++z)
        if (z != y)
          for (SpatialRelation r : {SpatialRelation::On, SpatialRelation::In})
            byTrajector[y].push_back(PerceivedRelation{r, y, z, std::nullopt, PerceptionSource::None});
  for (const PerceivedRelation& r : perceived) {
    if (r.relation == SpatialRelation::OnT || (!r.p && unlisted == UnlistedPairs::Unperceived)) continue;
    LOCI_REQUIRE(r.trajector < base.size() && r.landmark < base.size() && r.trajector != r.landmark,
                 "spatial worlds: a perceived relation names a bad object pair");
    LOCI_REQUIRE(!base[r.trajector], "spatial worlds: a base object is never a first argument");
    LOCI_REQUIRE(!r.p || (*r.p >= 0.0 && *r.p <= 1.0), "spatial worlds: a perceived value lies outside [0, 1]");
    byTrajector[r.trajector].push_back(r);
  }
  for (int y = 0; y < n_; ++y) {
    if (isBase(y)) continue;
    ++m_;
    buildRow(y, byTrajector[static_cast<std::size_t>(y)]);
  }
  findLandmarks();
}

void SpatialForest::buildRow(int y, std::vector<PerceivedRelation>& atoms) {
  // By landmark, On before In; of several entries for one atom the last counts.
  std::stable_sort(atoms.begin(), atoms.end(), [](const PerceivedRelation& a, const PerceivedRelation& b) {
    return a.landmark != b.landmark ? a.landmark < b.landmark : a.relation < b.relation;
  });
  Row& w = rows_[static_cast<std::size_t>(y)];
  w.supports = {-1}, w.containers = {-1}, w.onGain = {0.0}, w.inGain = {0.0};
  for (std::size_t i = 0; i < atoms.size(); ++i) {
    const PerceivedRelation& e = atoms[i];
    if (i + 1 < atoms.size() && atoms[i + 1].landmark == e.landmark && atoms[i + 1].relation == e.relation) continue;
    double t = 0.0, f = 0.0;  // log weights of the atom true / false (0: unperceived)
    if (e.p) {
      t = *e.p > 0.0 ? std::log(*e.p) : kNegInf;
      f = *e.p < 1.0 ? std::log1p(-*e.p) : kNegInf;
    }
    if (f > kNegInf) w.base += f;
    const int z = static_cast<int>(e.landmark);
    const double gain = t - (f > kNegInf ? f : 0.0);
    const bool on = e.relation == SpatialRelation::On;
    if (t > kNegInf) {
      (on ? w.supports : w.containers).push_back(z);
      (on ? w.onGain : w.inGain).push_back(gain);
    }
    if (f == kNegInf) {
      if (on) w.requiredOn = w.requiredOn == -1 ? z : -2;
      else w.requiredIn.push_back(z);
    }
  }
  double onPart = 0.0;
  if (w.requiredOn == -2) onPart = kNegInf;
  else if (w.requiredOn >= 0) onPart = w.onGain[findAfterNone(w.supports, w.requiredOn)];
  else onPart = *std::max_element(w.onGain.begin(), w.onGain.end());
  double inPart = 0.0;
  for (std::size_t k = 1; k < w.containers.size(); ++k)
    inPart += std::binary_search(w.requiredIn.begin(), w.requiredIn.end(), w.containers[k])
                  ? w.inGain[k]
                  : std::max(0.0, w.inGain[k]);
  w.upperBound = w.base + onPart + inPart;
}

void SpatialForest::findLandmarks() {
  // Breadth-first from each object along its supports and containers.
  std::vector<int> stamp(static_cast<std::size_t>(n_), -1), queue;
  for (int y = 0; y < n_; ++y) {
    if (isBase(y)) continue;
    auto& out = rows_[static_cast<std::size_t>(y)].landmarks;
    queue.assign(1, y);
    stamp[static_cast<std::size_t>(y)] = y;
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const int u = queue[head];
      if (isBase(u)) continue;
      for (const auto* targets : {&supports(u), &containers(u)})
        for (std::size_t k = 1; k < targets->size(); ++k) {
          const int v = (*targets)[k];
          if (stamp[static_cast<std::size_t>(v)] == y) continue;
          stamp[static_cast<std::size_t>(v)] = y;
          queue.push_back(v);
          out.push_back(v);
        }
    }
    std::sort(out.begin(), out.end());
  }
}

int SpatialForest::slot(int y, int z) const {
  const auto& v = row(y).landmarks;
  const auto it = std::lower_bound(v.begin(), v.end(), z);
  return it != v.end() && *it == z ? static_cast<int>(it - v.begin()) : -1;
}

bool SpatialForest::place(int y, int p, int q, const ObjectSets& in, const ObjectSets& l, Word* inY, Word* lY) const {
  if (p < 0 && q < 0) return false;  // (11)
  const std::size_t w = words_;
  Sets::clear(inY, w);
  Sets::clear(lY, w);
  if (q >= 0) {
    Sets::add(inY, q);
    Sets::unite(inY, in[static_cast<std::size_t>(q)], w);
  }
  if (p >= 0) {
    Sets::add(lY, p);
    Sets::unite(lY, l[static_cast<std::size_t>(p)], w);
  }
  Sets::forEach(inY, w, [&](int c) { Sets::unite(lY, l[static_cast<std::size_t>(c)], w); });
  if (Sets::has(inY, y) || Sets::has(lY, y)) return false;  // a cycle through y
  // (8): whatever contains something y rests on contains y.
  bool ok = true;
  Sets::forEach(lY, w, [&](int z) { ok = ok && Sets::subset(in[static_cast<std::size_t>(z)], inY, w); });
  if (!ok) return false;
  // (13): of two members of L(y), one rests on the other.
  Sets::forEach(lY, w, [&](int a) {
    if (!ok) return;
    const Word* la = l[static_cast<std::size_t>(a)];
    Sets::forEach(lY, w, [&](int b) {
      ok = ok && (b == a || Sets::has(la, b) || Sets::has(l[static_cast<std::size_t>(b)], a));
    });
  });
  return ok;
}

double SpatialForest::rowWeight(int y, int p, const Word* inY) const {
  const Row& w = row(y);
  if (w.requiredOn == -2 || (w.requiredOn >= 0 && p != w.requiredOn)) return kNegInf;
  double s = w.base;
  if (p >= 0) {
    const std::size_t k = findAfterNone(w.supports, p);
    if (k == 0) return kNegInf;
    s += w.onGain[k];
  }
  std::size_t required = 0;
  Sets::forEach(inY, words_, [&](int c) {
    const std::size_t k = findAfterNone(w.containers, c);
    if (k == 0) s = kNegInf;
    else s += w.inGain[k];
    if (std::binary_search(w.requiredIn.begin(), w.requiredIn.end(), c)) ++required;
  });
  return required == w.requiredIn.size() ? s : kNegInf;
}

RelationValues SpatialForest::world(const std::vector<int>& p, const ObjectSets& in, const ObjectSets& l) const {
  RelationValues w(base_.size());
  for (int x = 0; x < n_; ++x) {
    if (isBase(x)) continue;
    const std::size_t xi = static_cast<std::size_t>(x);
    if (p[xi] >= 0) w.set(SpatialRelation::On, xi, static_cast<std::size_t>(p[xi]));
    Sets::forEach(in[xi], words_, [&](int c) { w.set(SpatialRelation::In, xi, static_cast<std::size_t>(c)); });
    Sets::forEach(l[xi], words_, [&](int z) { w.set(SpatialRelation::OnT, xi, static_cast<std::size_t>(z)); });
  }
  return w;
}

SpatialMarginals SpatialForest::zeroMarginals() const {
  SpatialMarginals m;
  m.n = base_.size();
  m.rows.resize(base_.size());
  for (int y = 0; y < n_; ++y)
    for (int z : landmarks(y)) m.rows[static_cast<std::size_t>(y)].push_back({static_cast<std::uint32_t>(z), 0, 0, 0});
  return m;
}

}  // namespace loci
