// Simulated relation pairs per second at 1 and 2 threads (issue 15).
//
//   nice -n 19 build/bench/bench_physics [--scenes N] [--seed S] [--relations FOR,SUP,...]
//
// Runs the same seeded scenes (every relation measured unless --relations says
// otherwise) on 1 thread, the baseline, then on 2 threads, and prints per run the
// scenes, pairs, physics steps, wall time, pairs per second and the speed-up against
// the 1-thread run of the same command. It also checks that both runs produced the same
// features and truths (the simulation is reproducible for any thread count).
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "physics/relation_simulator.h"

namespace {

using namespace loci;

struct Run {
  SimulationSummary summary;
  std::vector<Eigen::MatrixXd> features, truths;
};

Run simulate(RelationSimulatorParams p, std::size_t threads) {
  p.threads = threads;
  Run r;
  r.summary = RelationSimulator(p).run([&](const SimulatedScene& s) {
    r.features.push_back(s.features);
    r.truths.push_back(s.truths);
  });
  return r;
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
  std::printf("%-8s %7s %8s %10s %9s %11s %8s\n", "threads", "scenes", "pairs", "steps", "seconds", "pairs/s", "speedup");
  const Run one = simulate(p, 1);
  const Run two = simulate(p, 2);
  const double base = static_cast<double>(one.summary.pairs) / one.summary.seconds;
  for (const auto& [threads, run] : {std::pair<int, const Run*>{1, &one}, {2, &two}}) {
    const SimulationSummary& s = run->summary;
    const double rate = static_cast<double>(s.pairs) / s.seconds;
    std::printf("%-8d %7zu %8zu %10zu %9.2f %11.1f %8.2f\n", threads, s.scenes, s.pairs, s.steps, s.seconds, rate,
                rate / base);
  }
  const bool identical = same(one, two);
  std::printf("unsettled scenes: %zu; 1- and 2-thread runs %s\n", one.summary.unsettled,
              identical ? "identical" : "DIFFER");
  return identical ? 0 : 1;
}
