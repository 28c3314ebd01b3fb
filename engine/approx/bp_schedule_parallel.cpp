// The Parallel schedule of LoopyBP (flooding): each pass computes every message from
// the previous pass's messages, into a second message array, then swaps the two.
#include <algorithm>
#include <cstdint>

#include "engine/approx/bp_kernels.h"
#include "engine/approx/loopy_bp.h"

namespace loci {

template <bool Log, bool Max>
LoopyBP::ScheduleRun LoopyBP::runParallel(const Stopwatch& clock) {
  next_.resize(msg_.size());
  prodNext_.resize(prod_.size());
  const std::uint32_t n = static_cast<std::uint32_t>(L_.numVariables());
  return passLoop(clock, [&] {
    double md = 0.0;
    const double *M = msg_.data(), *P = prod_.data();
    double *Mnext = next_.data(), *Pnext = prodNext_.data();
    for (std::uint32_t v = 0; v < n; ++v) md = std::max(md, sweepVariable<Log, Max>(v, M, P, Mnext, Pnext));
    msg_.swap(next_);
    prod_.swap(prodNext_);
    return md;
  });
}

template LoopyBP::ScheduleRun LoopyBP::runParallel<false, false>(const Stopwatch&);
template LoopyBP::ScheduleRun LoopyBP::runParallel<false, true>(const Stopwatch&);
template LoopyBP::ScheduleRun LoopyBP::runParallel<true, false>(const Stopwatch&);
template LoopyBP::ScheduleRun LoopyBP::runParallel<true, true>(const Stopwatch&);

}  // namespace loci
