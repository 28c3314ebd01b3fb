// The Sequential schedule of LoopyBP (Gauss-Seidel): each pass updates the messages in
// place, variable by variable in VarId order, each variable's incoming messages in
// factor order.
#include <algorithm>
#include <cstdint>

#include "engine/approx/bp_kernels.h"
#include "engine/approx/loopy_bp.h"

namespace loci {

template <bool Log, bool Max>
LoopyBP::ScheduleRun LoopyBP::runSequential(const Stopwatch& clock) {
  const std::uint32_t n = static_cast<std::uint32_t>(L_.numVariables());
  // In place: the messages into v change only while v is swept, which keeps prod_ valid.
  return passLoop(clock, [&] {
    double md = 0.0;
    double *M = msg_.data(), *P = prod_.data();
    for (std::uint32_t v = 0; v < n; ++v)
      md = std::max(md, sweepVariable<Log, Max>(v, M, P, M, P, work_[0]));
    return md;
  });
}

template LoopyBP::ScheduleRun LoopyBP::runSequential<false, false>(const Stopwatch&);
template LoopyBP::ScheduleRun LoopyBP::runSequential<false, true>(const Stopwatch&);
template LoopyBP::ScheduleRun LoopyBP::runSequential<true, false>(const Stopwatch&);
template LoopyBP::ScheduleRun LoopyBP::runSequential<true, true>(const Stopwatch&);

}  // namespace loci
