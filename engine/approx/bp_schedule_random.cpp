// The Random schedule of LoopyBP: like Sequential (in place, each variable's incoming
// messages in factor order), in a fresh random order each pass (SeededRandom from
// Params::seed). The order is drawn in blocks of kRandomBlock consecutive variables: the
// blocks are shuffled, and the variables within each block. A fully shuffled order
// misses the cache at nearly every variable of a large graph; this one reads memory in
// runs as long as a block, and the data of the variables a few steps ahead are
// prefetched, so that a pass costs about what a Sequential pass costs.
#include <algorithm>
#include <cstdint>
#include <span>

#include "engine/approx/bp_kernels.h"
#include "engine/approx/loopy_bp.h"

namespace loci {

namespace {

constexpr std::uint32_t kRandomBlock = 64;
constexpr std::uint32_t kOwnAhead = 16, kNeighboursAhead = 4;  // prefetch distances, in variables

template <class T>
void prefetchRange(const T* begin, const T* end) {
  for (const char* p = reinterpret_cast<const char*>(begin); p < reinterpret_cast<const char*>(end); p += 64)
    __builtin_prefetch(p);
}

}  // namespace

template <bool Log, bool Max>
LoopyBP::ScheduleRun LoopyBP::runRandom(const Stopwatch& clock) {
  const std::uint32_t n = static_cast<std::uint32_t>(L_.numVariables());
  const std::uint32_t nb = (n + kRandomBlock - 1) / kRandomBlock;
  std::vector<std::uint32_t> blocks(nb);
  for (std::uint32_t b = 0; b < nb; ++b) blocks[b] = b;
  return passLoop(clock, [&] {
    double md = 0.0;
    double *M = msg_.data(), *P = prod_.data();
    rng_.shuffle(std::span(blocks));
    std::uint32_t* order = order_.data();
    for (std::uint32_t b : blocks) {
      const std::uint32_t lo = b * kRandomBlock, hi = std::min(n, lo + kRandomBlock);
      for (std::uint32_t v = lo; v < hi; ++v) *order++ = v;
      rng_.shuffle(std::span(order - (hi - lo), order));
    }
    order = order_.data();
    for (std::uint32_t k = 0; k < n; ++k) {
      if (k + kOwnAhead < n) {
        const std::uint32_t u = order[k + kOwnAhead], e0 = L_.varEdgeBegin[u], e1 = L_.varEdgeEnd[u];
        prefetchRange(pair_.data() + e0, pair_.data() + e1);
        prefetchRange(M + L_.msgOff[e0], M + L_.msgOff[e1]);
        __builtin_prefetch(P + L_.psiOff[u]);
        __builtin_prefetch(psi_.data() + L_.psiOff[u]);
      }
      if (k + kNeighboursAhead < n) {
        const std::uint32_t u = order[k + kNeighboursAhead];
        for (std::uint32_t e = L_.varEdgeBegin[u]; e < L_.varEdgeEnd[u]; ++e) {
          __builtin_prefetch(M + pair_[e].rev);
          __builtin_prefetch(P + pair_[e].prodJ);
        }
      }
      md = std::max(md, sweepVariable<Log, Max>(order[k], M, P, M, P, work_[0]));
    }
    return md;
  });
}

template LoopyBP::ScheduleRun LoopyBP::runRandom<false, false>(const Stopwatch&);
template LoopyBP::ScheduleRun LoopyBP::runRandom<false, true>(const Stopwatch&);
template LoopyBP::ScheduleRun LoopyBP::runRandom<true, false>(const Stopwatch&);
template LoopyBP::ScheduleRun LoopyBP::runRandom<true, true>(const Stopwatch&);

}  // namespace loci
