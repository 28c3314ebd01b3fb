// Scene reasoning time for synthetic scenes of 3, 5, 10, 20 and 30 objects
// (sim/synthetic_scenes.h: n / 10 base tables with stacks of books and open
// boxes holding books), through the whole pipeline: perception JSON -> perceived
// values (geometry) -> grounding of the spatial axioms -> inference (auto: exact up to
// 5 non-base objects, else approximate; plus forced approximate for every size).
//
// Google Benchmark timings per stage, then a summary table (median of --repeat runs,
// default 3) with grounding size, method, iterations and the ratio of each total
// against the 3-object scene measured in the same run.
//   build/bench/bench_scene                 # everything
//   build/bench/bench_scene --summary-only  # only the table
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "perception/perception_json.h"
#include "engine/base/stopwatch.h"
#include "scene/scene_reasoner.h"
#include "scene/spatial_axiom_model.h"
#include "sim/synthetic_scenes.h"

namespace {

using loci::SceneMethod;

loci::SceneReasonerParams paramsFor(SceneMethod m) {
  loci::SceneReasonerParams p;
  p.method = m;
  return p;
}

void BM_Perceive(benchmark::State& state) {
  const loci::Scene s = loci::parsePerception(loci::testing::syntheticScene(static_cast<std::size_t>(state.range(0))));
  for (auto _ : state) benchmark::DoNotOptimize(loci::perceiveRelations(s));
}

void BM_Ground(benchmark::State& state) {
  const loci::Scene s = loci::parsePerception(loci::testing::syntheticScene(static_cast<std::size_t>(state.range(0))));
  const auto perceived = loci::perceiveRelations(s);
  const auto& model = loci::spatialAxiomModel();
  std::size_t factors = 0;
  for (auto _ : state) {
    const loci::SceneGrounding g(s, perceived, model);
    factors = g.graph().numFactors();
  }
  state.counters["factors"] = static_cast<double>(factors);
}

void BM_Infer(benchmark::State& state, SceneMethod m) {
  const loci::Scene s = loci::parsePerception(loci::testing::syntheticScene(static_cast<std::size_t>(state.range(0))));
  const loci::SceneGrounding g(s, loci::perceiveRelations(s), loci::spatialAxiomModel());
  const loci::SceneReasoner reasoner(paramsFor(m));
  loci::SceneReasoning r;
  for (auto _ : state) r = reasoner.infer(s, g);
  state.counters["exact"] = r.method == "exact" ? 1 : 0;
  state.counters["iterations"] = static_cast<double>(r.iterations);
  state.counters["feasible"] = r.feasible ? 1 : 0;
}

void registerAll() {
  for (long n : {3, 5, 10, 20, 30}) {
    benchmark::RegisterBenchmark("BM_Perceive", BM_Perceive)->Arg(n)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark("BM_Ground", BM_Ground)->Arg(n)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark("BM_InferAuto", BM_Infer, SceneMethod::Auto)->Arg(n)->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark("BM_InferApproximate", BM_Infer, SceneMethod::Approximate)
        ->Arg(n)
        ->Unit(benchmark::kMillisecond);
  }
}

struct Row {
  std::size_t n = 0;
  loci::SceneReasoning r;
  double perceive = 0, ground = 0, infer = 0, total = 0;
};

Row measure(std::size_t n, SceneMethod m, int repeat) {
  std::vector<Row> runs;
  for (int k = 0; k < repeat; ++k) {
    Row row;
    row.n = n;
    const loci::Stopwatch t0;
    const loci::Scene s = loci::parsePerception(loci::testing::syntheticScene(n));
    const auto perceived = loci::perceiveRelations(s);
    row.perceive = t0.seconds();
    const loci::Stopwatch t1;
    const loci::SceneGrounding g(s, perceived, loci::spatialAxiomModel());
    row.ground = t1.seconds();
    const loci::Stopwatch t2;
    row.r = loci::SceneReasoner(paramsFor(m)).infer(s, g);
    row.infer = t2.seconds();
    row.total = t0.seconds();
    runs.push_back(std::move(row));
  }
  std::sort(runs.begin(), runs.end(), [](const Row& a, const Row& b) { return a.total < b.total; });
  return runs[runs.size() / 2];
}

void summary(int repeat) {
  (void)loci::spatialAxiomModel();  // model parse once, outside the timings
  for (SceneMethod m : {SceneMethod::Auto, SceneMethod::Approximate}) {
    std::printf("\nscene reasoning, --method %s (median of %d; ratio = total / total of the 3-object scene)\n",
                loci::toString(m).c_str(), repeat);
    std::printf("%4s %6s %8s %6s %-12s %-40s %6s %5s %9s %9s %9s %9s %7s\n", "n", "vars", "factors", "aux", "method",
                "solver", "iters", "conv", "perceive", "ground", "infer", "total", "ratio");
    double base = 0, last = 0;
    for (std::size_t n : {3, 5, 10, 20, 30}) {
      const Row row = measure(n, m, repeat);
      if (n == 3) base = row.total;
      last = row.total;
      std::printf("%4zu %6zu %8zu %6zu %-12s %-40s %6zu %5s %8.1fms %8.1fms %8.1fms %8.1fms %7.1f%s\n", n,
                  row.r.variables, row.r.factors, row.r.auxiliaryVariables, row.r.method.c_str(),
                  row.r.solver.c_str(), row.r.iterations, row.r.converged ? "yes" : "no", 1e3 * row.perceive,
                  1e3 * row.ground, 1e3 * row.infer, 1e3 * row.total, row.total / base,
                  row.r.feasible ? "" : "  INFEASIBLE");
    }
    std::printf("30 objects: %.1f ms in all, %.1f x the 3-object scene; issue 4 target (< 1 s): %s\n", 1e3 * last,
                last / base, last < 1.0 ? "met" : "NOT met");
  }
}

}  // namespace

int main(int argc, char** argv) {
  int repeat = 3;
  bool summaryOnly = false;
  std::vector<char*> rest;
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "--summary-only") == 0) summaryOnly = true;
    else if (std::strcmp(argv[i], "--repeat") == 0 && i + 1 < argc) repeat = std::max(1, std::atoi(argv[++i]));
    else rest.push_back(argv[i]);
  }
  if (!summaryOnly) {
    int n = static_cast<int>(rest.size());
    registerAll();
    benchmark::Initialize(&n, rest.data());
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
  }
  summary(repeat);
  return 0;
}
