// The cost of JunctionTreeParams::progress: JT sum-product and max-product on random
// binary grids, with no callback (the baseline, measured in the same run) and with one
// that counts and reads the clock on every call, as the CLI's progress bar does.
//
//   build/bench/bench_jt_progress [--benchmark_repetitions=N]
#include <benchmark/benchmark.h>

#include <random>

#include "engine/base/stopwatch.h"
#include "engine/exact/junction_tree.h"

namespace {

using namespace loci;

// An n x n grid of binary variables with random positive unaries and pair tables.
FactorGraph grid(std::size_t n) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.1, 2.0);
  FactorGraph g;
  for (std::size_t i = 0; i < n * n; ++i) g.addVariable(Variable("v" + std::to_string(i), 2));
  auto table = [&](std::size_t k) {
    std::vector<double> t(k);
    for (double& x : t) x = u(rng);
    return t;
  };
  for (VarId v = 0; v < n * n; ++v) {
    g.addFactor(Factor({v}, {2}, table(2)));
    if ((v + 1) % n != 0) g.addFactor(Factor({v, VarId(v + 1)}, {2, 2}, table(4)));
    if (v + n < n * n) g.addFactor(Factor({v, VarId(v + n)}, {2, 2}, table(4)));
  }
  return g;
}

void run(benchmark::State& state, bool withProgress) {
  const FactorGraph g = grid(static_cast<std::size_t>(state.range(0)));
  JunctionTreeParams p;
  p.map = true;
  double calls = 0.0, shown = 0.0;
  Stopwatch clock;
  if (withProgress)
    p.progress = [&](const JunctionTreeProgress& at) {
      calls += 1.0;
      if (clock.seconds() > shown + 1.0) shown = at.done;  // what a bar does: look at the time
    };
  for (auto _ : state) benchmark::DoNotOptimize(JunctionTree(p).run(g).logZ);
  state.counters["callbacks"] = benchmark::Counter(calls, benchmark::Counter::kAvgIterations);
}

void BM_JtNoProgress(benchmark::State& state) { run(state, false); }
void BM_JtWithProgress(benchmark::State& state) { run(state, true); }

BENCHMARK(BM_JtNoProgress)->Arg(8)->Arg(14)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_JtWithProgress)->Arg(8)->Arg(14)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
