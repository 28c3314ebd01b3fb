// Simulated relation pairs per second at 1 and 2 threads (issue 15).
//
//   nice -n 19 build/bench/bench_physics [--scenes N] [--seed S] [--relations FOR,SUP,...]
//
// Runs the same seeded scenes (every relation measured unless --relations says
// otherwise) three times: on 1 thread with the experiments' speed-ups off (every
// rebuilt scene starts awake, every run goes its full length: the simulator before
// them), the baseline; on 1 thread with them (the defaults); and on 2 threads. Per run
// it prints the scenes, pairs, physics steps, wall and CPU time, seconds per scene,
// pairs per second and the speed-up against the baseline (wall clock; CPU seconds per
// scene are the fairer measure on a shared machine). It also checks that the 1- and
// 2-thread runs produced the same features and truths.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include "physics/relation_simulator.h"

namespace {

using namespace loci;

struct Run {
  SimulationSummary summary;
  double cpuSeconds = 0.0;  // of the whole process during the run
  std::vector<Eigen::MatrixXd> features, truths;
};

Run simulate(RelationSimulatorParams p, std::size_t threads) {
  p.threads = threads;
  Run r;
  const std::clock_t c0 = std::clock();
  r.summary = RelationSimulator(p).run([&](const SimulatedScene& s) {
    r.features.push_back(s.features);
    r.truths.push_back(s.truths);
  });
  r.cpuSeconds = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  return r;
}

// The experiments as they were before their speed-ups: awake starts, full-length runs.
RelationSimulatorParams withoutSpeedUps(RelationSimulatorParams p) {
  p.location.startAsleep = p.location.stopWhenDecided = false;
  p.constraint.startAsleep = false;
  p.support.stopWhenAsleep = false;
  return p;
}

bool same(const Run& a, const Run& b) {
  if (a.features.size() != b.features.size()) return false;
  for (std::size_t i = 0; i < a.features.size(); ++i) {
    if (a.features[i] != b.features[i]) return false;
    // NaN marks an unmeasured truth in both.
    if (!(a.truths[i].array() == b.truths[i].array() || (a.truths[i].array().isNaN() && b.truths[i].array().isNaN())).all())
      return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  RelationSimulatorParams p;
  p.scenes = 20;
  p.seed = 1;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--scenes")) p.scenes = std::strtoul(argv[i + 1], nullptr, 10);
    else if (!std::strcmp(argv[i], "--seed")) p.seed = std::strtoull(argv[i + 1], nullptr, 10);
    else if (!std::strcmp(argv[i], "--relations")) {
      p.relations.clear();
      std::string list = argv[i + 1];
      for (std::size_t at = 0; at <= list.size();) {
        const std::size_t comma = std::min(list.find(',', at), list.size());
        const auto r = parseFunctionalRelation(list.substr(at, comma - at));
        if (!r) {
          std::fprintf(stderr, "bench_physics: unknown relation in '%s'\n", argv[i + 1]);
          return 2;
        }
        p.relations.push_back(*r);
        at = comma + 1;
      }
    } else {
      std::fprintf(stderr, "usage: bench_physics [--scenes N] [--seed S] [--relations FOR,SUP,LOC,PRO,CON]\n");
      return 2;
    }
  }
  std::printf("%-14s %7s %8s %10s %9s %9s %10s %9s %8s\n", "run", "scenes", "pairs", "steps", "wall s", "cpu s",
              "cpu s/scn", "pairs/s", "speedup");
  const Run base = simulate(withoutSpeedUps(p), 1);
  const Run one = simulate(p, 1);
  const Run two = simulate(p, 2);
  const double baseRate = static_cast<double>(base.summary.pairs) / base.summary.seconds;
  for (const auto& [name, run] : {std::pair<const char*, const Run*>{"baseline-1", &base}, {"threads-1", &one},
                                  {"threads-2", &two}}) {
    const SimulationSummary& s = run->summary;
    const double rate = static_cast<double>(s.pairs) / s.seconds;
    std::printf("%-14s %7zu %8zu %10zu %9.2f %9.2f %10.3f %9.1f %8.2f\n", name, s.scenes, s.pairs, s.steps, s.seconds,
                run->cpuSeconds, run->cpuSeconds / static_cast<double>(s.scenes), rate, rate / baseRate);
  }
  std::printf("cpu time per scene, baseline / threads-1: %.2f\n",
              base.cpuSeconds / std::max(one.cpuSeconds, 1e-9));
  const bool identical = same(one, two);
  std::printf("unsettled scenes: %zu; 1- and 2-thread runs %s\n", one.summary.unsettled,
              identical ? "identical" : "DIFFER");
  return identical ? 0 : 1;
}
