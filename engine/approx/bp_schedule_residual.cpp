// The Residual schedule of LoopyBP: the variable whose incoming messages would change
// most (the largest residual) is updated next, all its incoming messages at once as in
// Sequential. Residuals are kept exact: updating v changes the cavities of v only, so
// the messages it feeds (from v's factors to their other variables) are recomputed,
// not applied, and their residuals re-keyed in an indexed max-heap over the variables.
// A binary pairwise factor's message to the other side is computed from v's side of
// the factor (its table transposed), so the data read are v's own and the old message.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "engine/approx/bp_kernels.h"
#include "engine/approx/indexed_max_heap.h"
#include "engine/approx/loopy_bp.h"
#include "engine/base/stopwatch.h"

namespace loci {

template <bool Log, bool Max>
LoopyBP::ScheduleRun LoopyBP::runResidual(const Stopwatch& clock) {
  const std::uint32_t ne = static_cast<std::uint32_t>(L_.numEdges());
  const std::uint32_t n = static_cast<std::uint32_t>(L_.numVariables());
  double* M = msg_.data();
  double* P = prod_.data();
  // rev[e]: the other edge of e's factor when it is binary pairwise (fast).
  std::vector<std::uint32_t> rev(ne, bp::kNoEdge);
  for (std::uint32_t e = 0; e < ne; ++e)
    if (fast_[e]) {
      const std::uint32_t fb = L_.factorEdgeBegin[L_.edgeFactor[e]];
      rev[e] = L_.factorEdges[fb] == e ? L_.factorEdges[fb + 1] : L_.factorEdges[fb];
    }
  std::vector<double>& res = res_;
  std::vector<double> key(n, 0.0);
  std::vector<double> scratch(L_.maxCard);  // update() writes the candidate here; it is not applied
  double* tmp = scratch.data();
  if (resStart_ && res.size() == ne) {
    // Local warm start: the kept residuals are exact but for the messages computed from
    // the changed variables' psi, i.e. those out of their factors to the other variables.
    for (std::uint32_t v : dirty_)
      for (std::uint32_t e = L_.varEdgeBegin[v]; e < L_.varEdgeBegin[v + 1]; ++e) {
        const std::uint32_t b = L_.edgeFactor[e];
        for (std::uint32_t q = L_.factorEdgeBegin[b]; q < L_.factorEdgeBegin[b + 1]; ++q)
          if (const std::uint32_t e3 = L_.factorEdges[q]; e3 != e)
            res[e3] = update<Log, Max>(e3, M, P, tmp, M + L_.msgOff[e3], work_[0]);
      }
  } else {
    res.assign(ne, 0.0);
    for (std::uint32_t e = 0; e < ne; ++e) res[e] = update<Log, Max>(e, M, P, tmp, M + L_.msgOff[e], work_[0]);
  }
  auto maxResidual = [&](std::uint32_t j) {
    double k = 0.0;
    for (std::uint32_t e = L_.varEdgeBegin[j]; e < L_.varEdgeBegin[j + 1]; ++e) k = std::max(k, res[e]);
    return k;
  };
  for (std::uint32_t v = 0; v < n; ++v) key[v] = maxResidual(v);
  IndexedMaxHeap heap(key);
  // A key only has to bound its variable's largest residual from above: it is raised
  // at once, but lowered only when the variable comes to the top.
  auto raise = [&](std::uint32_t j, double r) {
    if (r > heap.key(j)) heap.update(j, r);
  };
  const std::size_t limit = p_.maxIterations * static_cast<std::size_t>(ne);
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
    sweepVariable<Log, Max>(v, M, P, M, P, work_[0]);
    touched_[v] = 1;  // its belief and its factors' beliefs are to be recomputed
    updates += L_.degree(v);
    const double keep = p_.damping;  // a damped update leaves d times its residual
    const std::uint32_t po = L_.psiOff[v];
    for (std::uint32_t e = L_.varEdgeBegin[v]; e < L_.varEdgeBegin[v + 1]; ++e) {
      res[e] *= keep;
      if (const std::uint32_t e3 = rev[e]; e3 != bp::kNoEdge) {
        const PairEdge& pe = pair_[e];
        const double t[4] = {pe.t[0], pe.t[2], pe.t[1], pe.t[3]};  // transposed: into the other side
        const std::uint32_t off = L_.msgOff[e];
        const double* old = M + pe.rev;
        double o0, o1;
        if (bp::pairKernel<Log, Max>(t, P[po], P[po + 1], M[off], M[off + 1], o0, o1)) {
          if (keep > 0.0) o0 = damp<Log>(o0, old[0]);
          res[e3] = std::abs(bp::toLinValue<Log>(o0) - bp::toLinValue<Log>(old[0]));
        } else {
          res[e3] = update<Log, Max>(e3, M, P, tmp, M + pe.rev, work_[0]);
        }
        raise(L_.edgeVar[e3], res[e3]);
        continue;
      }
      const std::uint32_t b = L_.edgeFactor[e];
      for (std::uint32_t q = L_.factorEdgeBegin[b]; q < L_.factorEdgeBegin[b + 1]; ++q) {
        const std::uint32_t e3 = L_.factorEdges[q];
        if (e3 == e) continue;
        res[e3] = update<Log, Max>(e3, M, P, tmp, M + L_.msgOff[e3], work_[0]);
        raise(L_.edgeVar[e3], res[e3]);
      }
    }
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
