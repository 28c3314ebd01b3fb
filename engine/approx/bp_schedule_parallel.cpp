// The Parallel schedule of LoopyBP (flooding): each pass computes every message from
// the previous pass's messages, into a second message array, then swaps the two. With
// Params::threads > 1 the variables are cut into contiguous ranges of about equal edge
// counts, one task each; every message is computed from the same inputs whatever the
// split, and the largest change is a maximum, so the result does not depend on it.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "engine/approx/bp_kernels.h"
#include "engine/approx/loopy_bp.h"
#include "engine/base/thread_pool.h"

namespace loci {

template <bool Log, bool Max>
LoopyBP::ScheduleRun LoopyBP::runParallel(const Stopwatch& clock) {
  next_.resize(msg_.size());
  prodNext_.resize(prod_.size());
  const std::uint32_t n = static_cast<std::uint32_t>(L_.numVariables());
  ThreadPool pool(std::min<std::size_t>(ThreadPool::resolve(p_.threads), std::max<std::uint32_t>(1, n / 256)));
  // A few tasks per thread, so that a slow thread does not hold the pass up.
  const std::size_t tasks = pool.threads() == 1 ? 1 : 4 * pool.threads();
  std::vector<std::uint32_t> cut(tasks + 1, n);
  cut[0] = 0;
  const double perTask = static_cast<double>(L_.numEdges() + n) / static_cast<double>(tasks);
  std::size_t upTo = 0;  // edges and variables up to v
  for (std::uint32_t v = 0, t = 1; v < n && t < tasks; ++v)
    if (static_cast<double>(upTo += L_.degree(v) + 1) >= perTask * t) cut[t++] = v + 1;
  while (work_.size() < pool.threads()) makeWork(work_.emplace_back());
  std::vector<double> taskDiff(tasks);
  return passLoop(clock, [&] {
    const double *M = msg_.data(), *P = prod_.data();
    double *Mnext = next_.data(), *Pnext = prodNext_.data();
    pool.run(tasks, [&](std::size_t t, std::size_t worker) {
      double md = 0.0;
      for (std::uint32_t v = cut[t]; v < cut[t + 1]; ++v)
        md = std::max(md, sweepVariable<Log, Max>(v, M, P, Mnext, Pnext, work_[worker]));
      taskDiff[t] = md;
    });
    msg_.swap(next_);
    prod_.swap(prodNext_);
    return *std::max_element(taskDiff.begin(), taskDiff.end());
  });
}

template LoopyBP::ScheduleRun LoopyBP::runParallel<false, false>(const Stopwatch&);
template LoopyBP::ScheduleRun LoopyBP::runParallel<false, true>(const Stopwatch&);
template LoopyBP::ScheduleRun LoopyBP::runParallel<true, false>(const Stopwatch&);
template LoopyBP::ScheduleRun LoopyBP::runParallel<true, true>(const Stopwatch&);

}  // namespace loci
