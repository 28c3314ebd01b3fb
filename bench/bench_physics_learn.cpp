// The issue-15 benchmark of the learned relation models: simulates a seeded set of
// scenes (or reads a data file), cross-validates a model per relation with 10 folds
// split by scene, and reports the AUC (mean, spread over folds) against the targets
// (FOR, SUP, LOC >= 0.9; PRO, CON >= 0.8), with the measured time per scene and what
// 5,000 scenes would cost at that rate.
//
//   nice -n 19 build/bench/bench_physics_learn [--scenes N] [--seed S] [--threads T]
//                                              [--folds K] [--data FILE] [--out FILE]
//
// --data skips the simulation; --out keeps the simulated data. Every relation is
// measured on the same scenes (the reference simulated 5,000 scenes per relation).
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "engine/base/error.h"
#include "engine/base/stopwatch.h"
#include "physics/relation_cross_validation.h"
#include "physics/relation_simulator.h"

namespace {

using namespace loci;

double target(FunctionalRelation r) {
  return r == FunctionalRelation::PRO || r == FunctionalRelation::CON ? 0.8 : 0.9;
}

}  // namespace

int main(int argc, char** argv) {
  RelationSimulatorParams p;
  p.scenes = 100;
  p.seed = 1;
  std::string data, out = "/tmp/bench_physics_learn.jsonl";
  RelationCrossValidationParams cvp;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--scenes")) p.scenes = std::strtoul(argv[i + 1], nullptr, 10);
    else if (!std::strcmp(argv[i], "--seed")) p.seed = std::strtoull(argv[i + 1], nullptr, 10);
    else if (!std::strcmp(argv[i], "--threads")) p.threads = std::strtoul(argv[i + 1], nullptr, 10);
    else if (!std::strcmp(argv[i], "--data")) data = argv[i + 1];
    else if (!std::strcmp(argv[i], "--out")) out = argv[i + 1];
    else if (!std::strcmp(argv[i], "--folds")) cvp.folds = std::strtoul(argv[i + 1], nullptr, 10);
    else {
      std::fprintf(stderr, "usage: bench_physics_learn [--scenes N] [--seed S] [--threads T] [--folds K] [--data FILE] [--out FILE]\n");
      return 2;
    }
  }
  if (data.empty()) {
    const SimulationSummary s = RelationSimulator(p).write(out);
    const double perScene = s.seconds * static_cast<double>(p.threads) / static_cast<double>(s.scenes);
    std::printf("simulated %zu scenes (%zu unsettled), %zu pairs in %.1f s on %zu thread(s): %.2f s per scene and "
                "thread;\n5,000 scenes would take %.0f s of one core (%.1f h)\n",
                s.scenes, s.unsettled, s.pairs, s.seconds, p.threads, perScene, 5000 * perScene,
                5000 * perScene / 3600);
    data = out;
  }
  const RelationDataset d = RelationDataset::load(data);
  std::printf("%zu pairs of %zu scenes from %s\n", d.size(), d.scenesRead, data.c_str());
  std::printf("%-5s %9s %9s %9s %9s %9s %8s %7s %8s\n", "rel", "positive", "AUC mean", "sd folds", "min", "max",
              "target", "met", "seconds");
  bool all = true;
  for (FunctionalRelation r : kFunctionalRelations) {
    const Stopwatch clock;
    CrossValidationResult cv;
    try {
      cv = RelationCrossValidation(cvp).run(d, r);
    } catch (const Error& e) {  // too few scenes or positives for the folds: say so, go on
      std::printf("%-5s not evaluated: %s\n", functionalRelationName(r).c_str(), e.what());
      all = false;
      continue;
    }
    const bool met = cv.meanAuc >= target(r);
    all = all && met;
    std::printf("%-5s %9.0f %9.4f %9.4f %9.4f %9.4f %8.1f %7s %8.1f\n", functionalRelationName(r).c_str(),
                d.targets(r).sum(), cv.meanAuc, cv.stddevAuc, cv.minAuc, cv.maxAuc, target(r), met ? "yes" : "NO",
                clock.seconds());
  }
  return all ? 0 : 1;
}
