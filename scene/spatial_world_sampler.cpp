#include "scene/spatial_world_sampler.h"
#include "engine/base/stopwatch.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

#include "engine/base/error.h"
#include "scene/spatial_forest.h"

namespace loci {
namespace {

constexpr double kNegInf = -std::numeric_limits<double>::infinity();
using Sets = ObjectSets;
using Word = ObjectSets::Word;

// One world in forest form, re-derived from (p, q).
class State {
  const SpatialForest& f_;

 public:
  explicit State(const SpatialForest& f)
      : f_(f), p(static_cast<std::size_t>(f.size()), -1), q(p), in(f.sets()), l(f.sets()), mark_(p.size(), 0) {}

  // Derives In and L in an order that places each object after its targets; the log
  // weight, or -inf when (p, q) is no world (a cycle or a failed check).
  double derive() {
    std::fill(mark_.begin(), mark_.end(), 0);
    for (std::size_t x = 0; x < p.size(); ++x) Sets::clear(in[x], f_.words()), Sets::clear(l[x], f_.words());
    double w = 0.0;
    for (int x = 0; x < f_.size(); ++x) {
      if (f_.isBase(x) || mark_[static_cast<std::size_t>(x)] == 2) continue;
      if (!visit(x, w)) return kNegInf;
    }
    return w;
  }

  std::vector<int> p, q;
  ObjectSets in, l;

 private:
  bool visit(int x, double& w) {
    const std::size_t xi = static_cast<std::size_t>(x);
    if (mark_[xi] == 2) return true;
    if (mark_[xi] == 1) return false;  // a cycle
    mark_[xi] = 1;
    for (int t : {p[xi], q[xi]})
      if (t >= 0 && !f_.isBase(t) && !visit(t, w)) return false;
    if (!f_.place(x, p[xi], q[xi], in, l, in[xi], l[xi])) return false;
    const double wx = f_.rowWeight(x, p[xi], in[xi]);
    if (wx == kNegInf) return false;
    w += wx;
    mark_[xi] = 2;
    return true;
  }

  std::vector<std::uint8_t> mark_;
};

}  // namespace


SpatialSamples SpatialWorldSampler::run(const std::vector<bool>& base, const std::vector<PerceivedRelation>& perceived,
                                        const RelationValues& start, const Params& params) {
  const SpatialForest forest(base, perceived, params.unlisted);
  const int n = forest.size();
  const std::size_t words = forest.words();
  LOCI_REQUIRE(start.size() == base.size(), "spatial sampler: the start world has the wrong size");
  State s(forest);
  // The forests of the start world: p from On, q the innermost container (the one with
  // the most containers of its own).
  for (int x = 0; x < n; ++x) {
    if (forest.isBase(x)) continue;
    const std::size_t xi = static_cast<std::size_t>(x);
    int innermost = -1, depth = -1;
    for (const RelationValues::Entry& e : start.row(xi)) {
      const int y = static_cast<int>(e.landmark);
      if (y == x) continue;
      if (e.has(SpatialRelation::On)) s.p[xi] = y;
      if (e.has(SpatialRelation::In)) {
        int d = 0;
        if (!forest.isBase(y))
          for (const RelationValues::Entry& f : start.row(e.landmark)) d += f.has(SpatialRelation::In) ? 1 : 0;
        if (d > depth) depth = d, innermost = y;
      }
    }
    s.q[xi] = innermost;
  }
  double w = s.derive();
  LOCI_REQUIRE(w > kNegInf && forest.world(s.p, s.in, s.l).equals(start),
               "spatial sampler: the start world does not satisfy the axioms with nonzero weight");

  SpatialSamples out;
  static_cast<SpatialMarginals&>(out) = forest.zeroMarginals();
  out.best = start;
  out.bestLogWeight = w;
  std::vector<int> order;
  for (int x = 0; x < n; ++x)
    if (!forest.isBase(x)) order.push_back(x);
  std::mt19937_64 rng(params.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  struct Option {
    int p, q;
    double w;
  };
  std::vector<Option> options;
  ObjectSets optionIn, optionL;  // row i: In and L of option i
  const Stopwatch clock;
  const std::size_t total = params.burnIn + params.sweeps;
  for (std::size_t sweep = 0; sweep < total; ++sweep) {
    if (clock.seconds() > params.maxSeconds) {
      out.timeLimited = true;
      break;
    }
    const bool counted = sweep >= params.burnIn;
    std::shuffle(order.begin(), order.end(), rng);
    for (int x : order) {
      const std::size_t xi = static_cast<std::size_t>(x);
      options.clear();
      double top = kNegInf;
      for (int a : forest.supports(x))
        for (int b : forest.containers(x)) {
          if (a < 0 && b < 0) continue;
          s.p[xi] = a, s.q[xi] = b;
          const double wa = s.derive();
          if (wa == kNegInf) continue;
          const std::size_t k = options.size();
          if (k >= optionIn.size()) optionIn.resize(2 * k + 1), optionL.resize(2 * k + 1);
          Sets::copy(optionIn[k], s.in[xi], words);
          Sets::copy(optionL[k], s.l[xi], words);
          options.push_back({a, b, wa});
          top = std::max(top, wa);
        }
      // The current pair is always an option, so the list is never empty.
      double z = 0.0;
      for (Option& o : options) z += (o.w = std::exp(o.w - top));
      double u = unit(rng) * z;
      std::size_t pick = options.size() - 1;
      for (std::size_t i = 0; i < options.size(); ++i) {
        if (u < options[i].w) {
          pick = i;
          break;
        }
        u -= options[i].w;
      }
      if (counted)
        for (std::size_t k = 0; k < options.size(); ++k) {
          const Option& o = options[k];
          const double pr = o.w / z;
          auto& row = out.rows[xi];
          auto at = [&](int c) -> SpatialMarginals::Entry& { return row[static_cast<std::size_t>(forest.slot(x, c))]; };
          if (o.p >= 0) at(o.p).on += pr;
          Sets::forEach(optionIn[k], words, [&](int c) { at(c).in += pr; });
          Sets::forEach(optionL[k], words, [&](int c) { at(c).onT += pr; });
        }
      s.p[xi] = options[pick].p, s.q[xi] = options[pick].q;
      w = s.derive();
      if (w > out.bestLogWeight) {
        out.bestLogWeight = w;
        out.best = forest.world(s.p, s.in, s.l);
      }
    }
    if (counted) ++out.sweeps;
  }
  if (out.sweeps > 0)
    for (auto& row : out.rows)
      for (auto& e : row) {
        const double k = static_cast<double>(out.sweeps);
        e.on /= k, e.in /= k, e.onT /= k;
      }
  return out;
}

}  // namespace loci
