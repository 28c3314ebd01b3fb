#include "engine/inference.h"

#include "engine/exact/brute_force.h"
#include "engine/base/error.h"

namespace loci {

namespace {

InferenceResult runLoopyBP(const FactorGraph& g, const Evidence& e, const InferOptions& o) {
  LoopyBPParams sum = o.bp;
  sum.semiring = BPSemiring::SumProduct;
  InferenceResult r = LoopyBP::solve(g, e, sum);
  if (!o.map) return r;
  LoopyBPParams max = o.bp;
  max.semiring = BPSemiring::MaxProduct;
  max.factorBeliefs = false;
  const InferenceResult m = LoopyBP::solve(g, e, max);
  MapResult map = *m.map;
  if (!map.feasible && o.repairMap) {
    const FactorGraph conditioned = e.empty() ? g : condition(g, e);
    MapResult repaired = LocalSearchMap(o.search).run(conditioned, map.assignment);
    if (repaired.feasible) map = repaired;
  }
  if (map.feasible && r.logZ) map.logProbability = map.logScore - *r.logZ;  // Bethe log Z: approximate
  r.map = map;
  return r;
}

}  // namespace

InferenceResult infer(const FactorGraph& g, const Evidence& e, const InferOptions& options) {
  switch (options.method) {
    case Method::BruteForce: {
      InferenceResult r = BruteForce().run(g, e);
      if (!options.map) r.map.reset();
      return r;
    }
    case Method::JunctionTree: {
      JunctionTreeParams p = options.jt;
      p.map = options.map;
      return JunctionTree(p).run(g, e);
    }
    case Method::LoopyBP: return runLoopyBP(g, e, options);
  }
  throw InvalidArgument("infer: unknown method");
}

}  // namespace loci
