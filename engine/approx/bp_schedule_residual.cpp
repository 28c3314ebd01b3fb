// The Residual schedule of LoopyBP: the variable whose incoming messages would change
// most (the largest residual) is updated next, all its incoming messages at once.
// Residuals are kept exact, and so is each edge's candidate: the fresh message the
// current messages give it (normalised, undamped). Updating v changes the cavities of
// v only, so the candidates it feeds (from v's factors to their other variables) are
// recomputed and their residuals re-keyed in an indexed max-heap over the variables;
// updating a variable then applies its candidates, with no message computed twice.
// Candidates, residuals and the heap are kept between runs (local warm starts,
// loopy_bp.h), so a run after a local change starts from the changed variables alone.
#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/approx/bp_kernels.h"
#include "engine/approx/indexed_max_heap.h"
#include "engine/approx/loopy_bp.h"
#include "engine/base/stopwatch.h"

namespace loci {

template <bool Log, bool Max>
double LoopyBP::candidate(std::uint32_t e, const double* M, const double* P, double* dst, Work& w) const {
  const std::uint32_t c = L_.card[L_.edgeVar[e]];
  const double* old = M + L_.msgOff[e];
  double o0, o1;
  if (fast_[e] && pairMessage<Log, Max>(pair_[e], M, P, o0, o1)) {
    dst[0] = o0;
    dst[1] = o1;
  } else if (!computeGeneric<Log, Max>(e, M, dst, w) || !bp::normalise<Log>(dst, c)) {
    inconsistent("the message to '" + graph().variable(L_.edgeVar[e]).name() + "' is zero");
  }
  double diff = 0.0;
  for (std::uint32_t s = 0; s < c; ++s) {
    const double x = p_.damping > 0.0 ? damp<Log>(dst[s], old[s]) : dst[s];
    diff = std::max(diff, std::abs(bp::toLinValue<Log>(x) - bp::toLinValue<Log>(old[s])));
  }
  return diff;
}

template <bool Log, bool Max>
LoopyBP::ScheduleRun LoopyBP::runResidual(const Stopwatch& clock) {
  const std::uint32_t ne = static_cast<std::uint32_t>(L_.numEdges());
  const std::uint32_t slots = static_cast<std::uint32_t>(L_.numSlots());
  const std::uint32_t n = static_cast<std::uint32_t>(L_.numVariables());
  double* M = msg_.data();
  double* P = prod_.data();
  std::vector<double>& res = res_;
  IndexedMaxHeap& heap = heap_;
  // A key only has to bound its variable's largest residual from above: it is raised
  // at once, but lowered only when the variable comes to the top.
  auto raise = [&](std::uint32_t j, double r) {
    if (r > heap.key(j)) heap.update(j, r);
  };
  auto maxResidual = [&](std::uint32_t j) {
    double k = 0.0;
    for (std::uint32_t e = L_.varEdgeBegin[j]; e < L_.varEdgeEnd[j]; ++e) k = std::max(k, res[e]);
    return k;
  };
  // The candidates fed by v's cavities: from v's factors to their other variables.
  auto refreshFrom = [&](std::uint32_t v) {
    for (std::uint32_t e = L_.varEdgeBegin[v]; e < L_.varEdgeEnd[v]; ++e) {
      const std::uint32_t b = L_.edgeFactor[e];
      for (std::uint32_t q = L_.factorEdgeBegin[b]; q < L_.factorEdgeBegin[b + 1]; ++q)
        if (const std::uint32_t e3 = L_.factorEdges[q]; e3 != e) {
          res[e3] = candidate<Log, Max>(e3, M, P, &cand_[L_.msgOff[e3]], work_[0]);
          raise(L_.edgeVar[e3], res[e3]);
        }
    }
  };
  if (resStart_ && res.size() == slots && cand_.size() == msg_.size() && heap.size() <= n) {
    // Local warm start: the kept candidates and residuals are exact but for those
    // computed from the changed variables' cavities; variables appended since (extend)
    // join the heap with key 0, their messages' residuals are raised here.
    while (heap.size() < n) heap.push(0.0);
    for (std::uint32_t v : dirty_) refreshFrom(v);
  } else {
    res.assign(slots, 0.0);
    cand_.resize(msg_.size());
    for (std::uint32_t e = 0; e < slots; ++e)
      if (L_.live(e)) res[e] = candidate<Log, Max>(e, M, P, &cand_[L_.msgOff[e]], work_[0]);
    std::vector<double> key(n, 0.0);
    for (std::uint32_t v = 0; v < n; ++v) key[v] = maxResidual(v);
    heap = IndexedMaxHeap(key);
  }
  const std::size_t limit = p_.maxIterations * static_cast<std::size_t>(ne);
  const double zero = Log ? bp::kNegInf : 0.0;
  std::size_t updates = 0, steps = 0, reported = 0;
  ScheduleRun s;
  for (;;) {
    if (heap.topKey() <= p_.tolerance) {
      s.stop = StopReason::Converged;
      break;
    }
    const std::uint32_t v = heap.top();
    // Keys may be stale-high (lazy): re-key and look again.
    if (const double k = maxResidual(v); k < heap.topKey()) {
      heap.update(v, k);
      continue;
    }
    if (updates + L_.degree(v) > limit) break;
    // The time limit is checked every 256 steps, not after each.
    if (steps++ % 256 == 0 && clock.seconds() > p_.maxSeconds) {
      s.stop = StopReason::TimeLimit;
      break;
    }
    // Apply v's candidates; a damped update leaves d times its residual.
    const double keep = p_.damping;
    const std::uint32_t c = L_.card[v];
    for (std::uint32_t e = L_.varEdgeBegin[v]; e < L_.varEdgeEnd[v]; ++e) {
      double* m = M + L_.msgOff[e];
      const double* fresh = &cand_[L_.msgOff[e]];
      for (std::uint32_t x = 0; x < c; ++x) {
        m[x] = keep > 0.0 ? damp<Log>(fresh[x], m[x]) : fresh[x];
        zeroMessage_ = zeroMessage_ || m[x] == zero;
      }
      res[e] *= keep;
    }
    refreshProd<Log>(v, M, P);
    touched_[v] = 1;  // its belief and its factors' beliefs are to be recomputed
    updates += L_.degree(v);
    refreshFrom(v);
    heap.update(v, maxResidual(v));
    for (; p_.progress && updates >= (reported + 1) * static_cast<std::size_t>(ne); ++reported)
      p_.progress({reported + 1, heap.topKey(), clock.seconds()});
  }
  s.passes = (updates + ne - 1) / ne;
  s.updates = updates;
  s.maxDiff = heap.topKey();
  return s;
}

template LoopyBP::ScheduleRun LoopyBP::runResidual<false, false>(const Stopwatch&);
template LoopyBP::ScheduleRun LoopyBP::runResidual<false, true>(const Stopwatch&);
template LoopyBP::ScheduleRun LoopyBP::runResidual<true, false>(const Stopwatch&);
template LoopyBP::ScheduleRun LoopyBP::runResidual<true, true>(const Stopwatch&);

}  // namespace loci
