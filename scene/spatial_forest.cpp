#include "scene/spatial_forest.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "engine/base/error.h"

namespace loci {
namespace {

constexpr double kNegInf = -std::numeric_limits<double>::infinity();

}  // namespace

double SpatialMarginals::marginal(SpatialRelation r, std::size_t x, std::size_t y) const {
  const std::size_t i = x * n + y;
  switch (r) {
    case SpatialRelation::On: return on.at(i);
    case SpatialRelation::In: return in.at(i);
    case SpatialRelation::OnT: return onT.at(i);
  }
  return 0.0;
}

SpatialForest::SpatialForest(const std::vector<bool>& base, const std::vector<PerceivedRelation>& perceived)
    : n_(static_cast<int>(base.size())), base_(base) {
  LOCI_REQUIRE(base.size() <= 64, "spatial worlds: at most 64 objects");
  const std::size_t nn = base.size() * base.size();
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
  supports_.resize(base.size()), containers_.resize(base.size());
  ub_.assign(base.size(), 0.0);
  for (int y = 0; y < n_; ++y) {
    if (isBase(y)) continue;
    ++m_;
    auto& sp = supports_[static_cast<std::size_t>(y)];
    auto& co = containers_[static_cast<std::size_t>(y)];
    sp.push_back(-1);
    co.push_back(-1);
    double bestOn = kNegInf, in = 0.0;
    for (int p = -1; p < n_; ++p) {
      if (p == y) continue;
      if (p >= 0 && onTrue_[at(y, p)] > kNegInf) sp.push_back(p);
      double row = 0.0;
      for (int z = 0; z < n_; ++z)
        if (z != y) row += z == p ? onTrue_[at(y, z)] : onFalse_[at(y, z)];
      bestOn = std::max(bestOn, row);
    }
    for (int q = 0; q < n_; ++q) {
      if (q == y) continue;
      if (inTrue_[at(y, q)] > kNegInf) co.push_back(q);
      in += std::max(inTrue_[at(y, q)], inFalse_[at(y, q)]);
    }
    ub_[static_cast<std::size_t>(y)] = bestOn + in;
  }
}

bool SpatialForest::place(int y, int p, int q, const std::vector<Mask>& in, const std::vector<Mask>& l, Mask& inY,
                          Mask& lY) const {
  if (p < 0 && q < 0) return false;  // (11)
  inY = q < 0 ? 0 : (bit(q) | in[static_cast<std::size_t>(q)]);
  lY = p < 0 ? 0 : (bit(p) | l[static_cast<std::size_t>(p)]);
  forEachBit(inY, [&](int c) { lY |= l[static_cast<std::size_t>(c)]; });
  bool ok = (inY | lY) & bit(y) ? false : true;  // a cycle through y
  // (8): whatever contains something y rests on contains y.
  forEachBit(lY, [&](int z) { ok = ok && (in[static_cast<std::size_t>(z)] & ~inY) == 0; });
  if (!ok) return false;
  // (13): of two members of L(y), one rests on the other.
  forEachBit(lY, [&](int a) {
    if (!ok) return;
    const Mask others = lY & ~bit(a) & ~l[static_cast<std::size_t>(a)];
    forEachBit(others, [&](int b) { ok = ok && (l[static_cast<std::size_t>(b)] & bit(a)) != 0; });
  });
  return ok;
}

double SpatialForest::rowWeight(int y, int p, Mask inY) const {
  double w = 0.0;
  for (int z = 0; z < n_; ++z) {
    if (z == y) continue;
    const std::size_t i = at(y, z);
    w += (z == p ? onTrue_[i] : onFalse_[i]) + ((inY & bit(z)) ? inTrue_[i] : inFalse_[i]);
  }
  return w;
}

RelationValues SpatialForest::world(const std::vector<int>& p, const std::vector<Mask>& in,
                                    const std::vector<Mask>& l) const {
  RelationValues w(base_.size());
  for (int x = 0; x < n_; ++x) {
    if (isBase(x)) continue;
    const std::size_t xi = static_cast<std::size_t>(x);
    if (p[xi] >= 0) w.set(SpatialRelation::On, xi, static_cast<std::size_t>(p[xi]));
    forEachBit(in[xi], [&](int c) { w.set(SpatialRelation::In, xi, static_cast<std::size_t>(c)); });
    forEachBit(l[xi], [&](int z) { w.set(SpatialRelation::OnT, xi, static_cast<std::size_t>(z)); });
  }
  return w;
}

}  // namespace loci
