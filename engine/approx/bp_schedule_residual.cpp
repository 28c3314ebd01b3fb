// The Residual schedule of LoopyBP: always the message whose recomputation changes most
// (its residual), from an indexed max-heap. Every message's next value is kept in a
// second array; applying one recomputes, and re-keys, the messages it feeds: those from
// the other factors of its variable to their other variables. A pass is as many
// updates as there are edges.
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
  const double tol = p_.tolerance;
  double* M = msg_.data();
  const double* P = prod_.data();
  next_.resize(msg_.size());
  std::vector<double> res(ne);
  for (std::uint32_t e = 0; e < ne; ++e) res[e] = update<Log, Max>(e, M, P, &next_[L_.msgOff[e]], M + L_.msgOff[e]);
  IndexedMaxHeap heap(res);
  const std::size_t limit = p_.maxIterations * static_cast<std::size_t>(ne);
  std::size_t updates = 0;
  ScheduleRun s;
  for (;;) {
    if (heap.topKey() <= tol) {
      s.stop = StopReason::Converged;
      break;
    }
    if (updates >= limit) break;
    // The time limit is checked every 1024 updates, not after each.
    if (updates % 1024 == 0 && clock.seconds() > p_.maxSeconds) {
      s.stop = StopReason::TimeLimit;
      break;
    }
    const std::uint32_t e = heap.top();
    std::copy(&next_[L_.msgOff[e]], &next_[L_.msgOff[e + 1]], M + L_.msgOff[e]);
    heap.update(e, 0.0);
    ++updates;
    if (p_.progress && updates % ne == 0) p_.progress({updates / ne, heap.topKey(), clock.seconds()});
    const std::uint32_t i = L_.edgeVar[e], a = L_.edgeFactor[e];
    refreshProd<Log>(i, M, prod_.data());
    for (std::uint32_t e2 = L_.varEdgeBegin[i]; e2 < L_.varEdgeBegin[i + 1]; ++e2) {
      const std::uint32_t b = L_.edgeFactor[e2];
      if (b == a) continue;
      for (std::uint32_t q = L_.factorEdgeBegin[b]; q < L_.factorEdgeBegin[b + 1]; ++q) {
        const std::uint32_t e3 = L_.factorEdges[q];
        if (e3 == e2) continue;
        heap.update(e3, update<Log, Max>(e3, M, P, &next_[L_.msgOff[e3]], M + L_.msgOff[e3]));
      }
    }
  }
  s.passes = (updates + ne - 1) / ne;
  s.maxDiff = heap.topKey();
  return s;
}

template LoopyBP::ScheduleRun LoopyBP::runResidual<false, false>(const Stopwatch&);
template LoopyBP::ScheduleRun LoopyBP::runResidual<false, true>(const Stopwatch&);
template LoopyBP::ScheduleRun LoopyBP::runResidual<true, false>(const Stopwatch&);
template LoopyBP::ScheduleRun LoopyBP::runResidual<true, true>(const Stopwatch&);

}  // namespace loci
