// Grounding time and size of the shipped spatial-axioms model over n objects (one of
// them a base object), n = 5, 10, 20, 40. Counters: variables, factors (all, with
// auxiliaries and evidence) and auxiliary variables. BM_CheckModel (parse + semantic
// pass) runs in the same command as a baseline for the ratio.
#include <benchmark/benchmark.h>

#include "dsl/ground/grounder.h"
#include "dsl/parser/parse.h"
#include "dsl/semantic/semantic.h"

namespace {

const std::string kModel = std::string(LOCI_SOURCE_DIR) + "/models/spatial_axioms.loci";

loci::dsl::Instances scene(std::size_t n) {
  loci::dsl::Instances in;
  for (std::size_t i = 0; i < n; ++i) in.addInstance("Object", "o" + std::to_string(i));
  in.addRelation("base", {"o" + std::to_string(n - 1)});
  for (std::size_t i = 0; i + 1 < n; ++i) in.addObservation("perceived_On", {"o" + std::to_string(i), "o" + std::to_string(i + 1)}, 0.8);
  return in;
}

void BM_CheckModel(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(loci::dsl::checkModel(loci::dsl::loadModels({kModel})));
}
BENCHMARK(BM_CheckModel)->Unit(benchmark::kMillisecond);

void BM_GroundAxioms(benchmark::State& state) {
  const auto model = loci::dsl::checkModel(loci::dsl::loadModels({kModel}));
  const auto n = static_cast<std::size_t>(state.range(0));
  const auto in = scene(n);
  std::size_t vars = 0, factors = 0, aux = 0;
  for (auto _ : state) {
    auto g = loci::dsl::Grounder().ground(model, in);
    vars = g.graph.numVariables();
    factors = g.graph.numFactors();
    aux = 0;
    for (bool a : g.auxiliary) aux += a;
    benchmark::DoNotOptimize(g);
  }
  state.counters["variables"] = static_cast<double>(vars);
  state.counters["factors"] = static_cast<double>(factors);
  state.counters["aux_variables"] = static_cast<double>(aux);
}
BENCHMARK(BM_GroundAxioms)->Arg(5)->Arg(10)->Arg(20)->Arg(40)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
