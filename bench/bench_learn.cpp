// Learning time against the number of records and of parameters.
//   BM_LearnConnectivity/N   phi_rc (11 x 11 symmetric, 65 free values) by ML from N
//                            labelled demo floor plans (sim/labelled_floor_plans.h) with
//                            models/room_topology.loci, standard errors included; N = 100
//                            is the baseline for the ratio, the target is under 10 s at
//                            N = 1000 (records are complete: counted once, so the time
//                            hardly grows with N).
//   BM_LearnPotentials/K     a pairwise potential over K states (K^2 values, one fixed)
//                            on a chain of 6 instances, 1000 sampled records, ML.
// Records are generated outside the timed loop. Counters: records, values, evaluations.
#include <benchmark/benchmark.h>

#include <random>

#include "dsl/parser/parse.h"
#include "dsl/semantic/semantic.h"
#include "kb/default/knowledge_base.h"
#include "learn/learner.h"
#include "learn/model_sampler.h"
#include "sim/labelled_floor_plans.h"

namespace {

using namespace loci;

const std::string kDir = std::string(LOCI_SOURCE_DIR) + "/examples/map";

void report(benchmark::State& state, const learn::LearnResult& r) {
  std::size_t learned = 0;
  for (const auto& v : r.values) learned += v.status == learn::ValueStatus::Learned;
  state.counters["records"] = static_cast<double>(r.records);
  state.counters["values"] = static_cast<double>(learned);
  state.counters["evaluations"] = static_cast<double>(r.evaluations);
}

void BM_LearnConnectivity(benchmark::State& state) {
  const KnowledgeBase kb = KnowledgeBase::load({KnowledgeBase::defaultFile()});
  const FloorPlan plan = FloorPlan::fromFile(kDir + "/floorplan.json", &kb.knowledge());
  const SensorModel sensors = SensorModel::fromFile(kDir + "/sensors.json", &kb.knowledge());
  LabelledFloorPlansParams lp;
  lp.plans = static_cast<std::size_t>(state.range(0));
  lp.properties = false;
  const learn::LearningData data = LabelledFloorPlans::generate(plan, kb.knowledge(), sensors, lp);
  const dsl::Model model = dsl::checkModel(dsl::loadModels({std::string(LOCI_SOURCE_DIR) + "/models/room_topology.loci"}));
  nlohmann::json instances = LabelledFloorPlans::instancesJson(plan, kb.knowledge());
  instances["instances"].erase("ObjectClass");  // room_topology.loci has areas only
  const dsl::Instances in = dsl::Instances::fromJson(instances);
  dsl::ParameterSet start;
  start.set("connectivity/hallway/hallway", 0.5);
  learn::LearnerParams p;
  p.grounding.placeholderParameters = true;
  p.parameters.symmetric = {"connectivity"};
  p.parameters.fixed = {"connectivity/hallway/hallway"};
  learn::LearnResult r;
  for (auto _ : state) r = learn::Learner(p).learn(model, &in, &start, data);
  report(state, r);
}
BENCHMARK(BM_LearnConnectivity)->Arg(100)->Arg(300)->Arg(1000)->Unit(benchmark::kMillisecond)->Iterations(1);

std::string potentialModel(std::size_t k) {
  std::string states;
  for (std::size_t s = 0; s < k; ++s) states += (s ? ", s" : "s") + std::to_string(s);
  return "domain C = {" + states + "};\ntype T;\nrelation link(T, T);\nvar x(t: T): C;\n"
         "potential phi: x(s), x(t) for s: T, t: T where link(s, t) { default: param(\"phi/{$1}/{$2}\", 1.0) }\n";
}

void BM_LearnPotentials(benchmark::State& state) {
  const auto k = static_cast<std::size_t>(state.range(0));
  const dsl::Model model = dsl::checkModel(dsl::parseModel(potentialModel(k), "bench.loci"));
  dsl::Instances in;
  for (int i = 0; i < 6; ++i) in.addInstance("T", "t" + std::to_string(i));
  for (int i = 0; i + 1 < 6; ++i) in.addRelation("link", {"t" + std::to_string(i), "t" + std::to_string(i + 1)});
  dsl::ParameterSet truth;
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0.3, 3.0);
  for (std::size_t a = 0; a < k; ++a)
    for (std::size_t b = 0; b < k; ++b) truth.set("phi/s" + std::to_string(a) + "/s" + std::to_string(b), u(rng));
  const dsl::GroundModel g = dsl::Grounder().ground(model, in, &truth);
  learn::ModelSampler sampler(g);
  learn::LearningData data;
  for (int i = 0; i < 1000; ++i) {
    const auto x = sampler.draw();
    learn::DataRecord r;
    for (VarId v = 0; v < x.size(); ++v) r.assignment[g.graph.variable(v).name()] = g.graph.variable(v).states()[x[v]];
    data.add(std::move(r));
  }
  learn::LearnerParams p;
  p.parameters.fixed = {"phi/s0/s0"};
  learn::LearnResult r;
  for (auto _ : state) r = learn::Learner(p).learn(model, &in, &truth, data);
  report(state, r);
}
BENCHMARK(BM_LearnPotentials)->Arg(3)->Arg(6)->Arg(11)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
