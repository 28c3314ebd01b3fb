// Loopy BP's schedules, damping and threads on the shared Ising grids, each against a
// baseline run in the same command:
//
//   build/bench/bench_bp_schedules [--max-passes N] [--cost-passes N] [--no-grid300]
//
// 1. Per grid and schedule, to tolerance 1e-9 (at most --max-passes passes, 10000 by
//    default; Residual: as many updates as that many passes): message updates, wall
//    time, why it stopped; ratios against Sequential on the same grid (updates, time,
//    time per update). On grid100_w10 also Sequential with each oscillation fallback.
// 2. Damping cost: --cost-passes passes (tolerance 0, so every run does the same work)
//    of Sequential and Parallel with damping 0.5 against the same undamped, linear and
//    log domain; ratio of time per update.
// 3. Thread scaling: --cost-passes passes of the Parallel schedule at 1 and 2 threads
//    (the same messages at both, checked), ratio of wall times.
// Times are the best of three runs, except part 1 (one run: the runs are long).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/approx/loopy_bp.h"
#include "engine/base/stopwatch.h"
#include "engine/graph/factor_graph.h"
#include "engine/io/fg_format.h"

namespace {

using namespace loci;

struct Timed {
  InferenceResult r;
  double secs = 0.0;
};

// Best wall time of `runs` cold runs (construction not timed).
Timed timeRun(const FactorGraph& g, const LoopyBPParams& p, int runs) {
  Timed t;
  t.secs = 1e300;
  for (int k = 0; k < runs; ++k) {
    LoopyBP bp(g, p);
    const Stopwatch clock;
    t.r = bp.run();
    t.secs = std::min(t.secs, clock.seconds());
  }
  return t;
}

std::string label(const LoopyBPParams& p) {
  std::string s = toString(p.schedule);
  if (p.fallback != BPFallback::None) s += "+" + toString(p.fallback);
  return s;
}

void printRow(const std::string& grid, const std::string& what, const Timed& t, const Timed& base) {
  const double perUpdate = t.secs / static_cast<double>(std::max<std::size_t>(1, t.r.updates));
  const double basePerUpdate = base.secs / static_cast<double>(std::max<std::size_t>(1, base.r.updates));
  std::printf("%-12s %-20s %12zu %8zu %9.3f %-16s %9.2e %8.2f %8.2f %9.2f\n", grid.c_str(), what.c_str(),
              t.r.updates, t.r.iterations, t.secs, toString(t.r.stop).c_str(), t.r.maxDiff,
              static_cast<double>(t.r.updates) / static_cast<double>(std::max<std::size_t>(1, base.r.updates)),
              t.secs / base.secs, perUpdate / basePerUpdate);
  for (const RunStage& st : t.r.stages)
    std::printf("%-12s   stage: %s, %zu passes, %s\n", "", st.what.c_str(), st.iterations, toString(st.stop).c_str());
}

void schedules(const std::string& name, const FactorGraph& g, std::size_t maxPasses) {
  LoopyBPParams p;
  p.tolerance = 1e-9;
  p.maxIterations = maxPasses;
  p.schedule = BPSchedule::Sequential;
  const Timed seq = timeRun(g, p, 1);
  for (BPSchedule s : {BPSchedule::Sequential, BPSchedule::Parallel, BPSchedule::Random, BPSchedule::Residual}) {
    p.schedule = s;
    printRow(name, label(p), s == BPSchedule::Sequential ? seq : timeRun(g, p, 1), seq);
  }
  if (name != "grid100_w10") return;
  p.schedule = BPSchedule::Sequential;
  for (BPFallback f : {BPFallback::Damping, BPFallback::Residual}) {
    p.fallback = f;
    printRow(name, label(p), timeRun(g, p, 1), seq);
  }
}

void dampingCost(const std::string& name, const FactorGraph& g, std::size_t passes) {
  for (BPSchedule s : {BPSchedule::Sequential, BPSchedule::Parallel})
    for (bool log : {false, true}) {
      LoopyBPParams p;
      p.schedule = s;
      p.logDomain = log;
      p.tolerance = 0.0;
      p.maxIterations = passes;
      const Timed plain = timeRun(g, p, 3);
      p.damping = 0.5;
      const Timed damped = timeRun(g, p, 3);
      const double ns = 1e9 / static_cast<double>(plain.r.updates);
      std::printf("%-12s %-11s %-7s %10.1f %10.1f %8.2f\n", name.c_str(), toString(s).c_str(), log ? "log" : "linear",
                  plain.secs * ns, damped.secs * ns, damped.secs / plain.secs);
    }
}

void threadScaling(const std::string& name, const FactorGraph& g, std::size_t passes) {
  LoopyBPParams p;
  p.schedule = BPSchedule::Parallel;
  p.tolerance = 0.0;
  p.maxIterations = passes;
  const Timed one = timeRun(g, p, 3);
  p.threads = 2;
  const Timed two = timeRun(g, p, 3);
  const double diff = maxMarginalDiff(one.r.marginals, two.r.marginals);
  std::printf("%-12s %10.3f %10.3f %8.2fx   max marginal difference %.1e\n", name.c_str(), one.secs, two.secs,
              one.secs / two.secs, diff);
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t maxPasses = 10000, costPasses = 200;
  bool grid300 = true;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--max-passes") && i + 1 < argc) maxPasses = std::strtoul(argv[++i], nullptr, 10);
    else if (!std::strcmp(argv[i], "--cost-passes") && i + 1 < argc) costPasses = std::strtoul(argv[++i], nullptr, 10);
    else if (!std::strcmp(argv[i], "--no-grid300")) grid300 = false;
    else {
      std::printf("usage: %s [--max-passes N] [--cost-passes N] [--no-grid300]\n", argv[0]);
      return std::strcmp(argv[i], "--help") ? 1 : 0;
    }
  }
  const std::string dir = std::string(LOCI_SHARED_DIR) + "/benchmarks/grids/";
  std::vector<std::string> names{"grid100_w05", "grid100_w10"};
  if (grid300) names.push_back("grid300_w05");
  std::vector<std::pair<std::string, FactorGraph>> grids;
  for (const std::string& n : names) {
    const std::string path = dir + n + ".fg";
    if (!std::filesystem::exists(path)) {
      std::printf("%s is absent: skipped\n", path.c_str());
      continue;
    }
    grids.emplace_back(n, readFgFile(path));
  }
  if (grids.empty()) return 0;

  std::printf("1. schedules to tolerance 1e-9, at most %zu passes; ratios against sequential on the same grid\n",
              maxPasses);
  std::printf("%-12s %-20s %12s %8s %9s %-16s %9s %8s %8s %9s\n", "grid", "schedule", "updates", "passes", "wall [s]",
              "stop", "max diff", "upd/seq", "time/seq", "t/upd/seq");
  for (const auto& [n, g] : grids) schedules(n, g, maxPasses);

  std::printf("\n2. damping cost: %zu passes, damping 0.5 against undamped (ns per message update)\n", costPasses);
  std::printf("%-12s %-11s %-7s %10s %10s %8s\n", "grid", "schedule", "domain", "undamped", "damped", "ratio");
  for (const auto& [n, g] : grids) dampingCost(n, g, costPasses);

  std::printf("\n3. thread scaling: parallel schedule, %zu passes (wall seconds)\n", costPasses);
  std::printf("%-12s %10s %10s %9s\n", "grid", "1 thread", "2 threads", "speedup");
  for (const auto& [n, g] : grids) threadScaling(n, g, costPasses);
  return 0;
}
