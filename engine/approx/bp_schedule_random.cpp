// The Random schedule of LoopyBP: like Sequential (in place, each variable's incoming
// messages in factor order), with the variable order reshuffled before each pass from
// an RNG seeded by Params::seed.
#include <algorithm>
#include <cstdint>

#include "engine/approx/bp_kernels.h"
#include "engine/approx/loopy_bp.h"

namespace loci {

template <bool Log, bool Max>
LoopyBP::ScheduleRun LoopyBP::runRandom(const Stopwatch& clock) {
  return passLoop(clock, [&] {
    double md = 0.0;
    double *M = msg_.data(), *P = prod_.data();
    std::shuffle(order_.begin(), order_.end(), rng_);
    for (std::uint32_t v : order_) md = std::max(md, sweepVariable<Log, Max>(v, M, P, M, P));
    return md;
  });
}

template LoopyBP::ScheduleRun LoopyBP::runRandom<false, false>(const Stopwatch&);
template LoopyBP::ScheduleRun LoopyBP::runRandom<false, true>(const Stopwatch&);
template LoopyBP::ScheduleRun LoopyBP::runRandom<true, false>(const Stopwatch&);
template LoopyBP::ScheduleRun LoopyBP::runRandom<true, true>(const Stopwatch&);

}  // namespace loci
