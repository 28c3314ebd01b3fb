// Conceptual-map update latency on a synthetic 100-area building, incremental
// (warm-started BP on the category graph, link messages carried over) against three
// baselines measured in the same run: a full rebuild (every area summed out again, a
// fresh category graph, cold BP), the full graph (the places' properties and the areas'
// counts as variables) built and solved by cold BP, and grounding the shipped models
// then cold BP. The ratios and the 5 ms target are printed at the end.
//
//   build/bench/bench_conceptual_map                      # latency benchmarks + ratios
//   build/bench/bench_conceptual_map --accuracy-seeds=60  # demo accuracy over seeds 1..60
//   build/bench/bench_conceptual_map --bp-schedule=sequential --bp-tol=1e-9   # other BP settings
//
// Structural updates are timed by the map's own UpdateReport (a new room behind a new
// door, then its removal); the others by the benchmark loop.
//
// The building: 10 hallway segments in a row (joined by doors), 9 rooms off each (one
// door each), and every third room also opens onto the next room: 100 areas, 108 doors,
// cycles in the area graph. Each area has 3 places with an appearance, shape and size
// observation at each, and a count report of computers at its first place.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "engine/approx/loopy_bp.h"
#include "engine/base/seeded_random.h"
#include "map/conceptual_map.h"
#include "map/conceptual_map_grounding.h"
#include "sim/grid_building.h"
#include "sim/map_demo.h"

namespace loci {
namespace {

const KnowledgeBase& kb() {
  static const KnowledgeBase k = MapDemo::knowledgeBase();
  return k;
}

struct Building {
  std::vector<InstanceUpdate> updates;
  std::vector<PlaceId> roomPlaces;  // first place of every room
  PlaceId nextId = 0;
};

Building building() {
  Building b;
  PlaceId id = 1;
  SeededRandom rng(5);
  const auto& k = kb().knowledge();
  auto area = [&](double x, double y, std::optional<PlaceId> from, bool hall) {
    const PlaceId first = id;
    for (int i = 0; i < 3; ++i) {
      std::optional<PlaceId> f = i == 0 ? from : std::optional<PlaceId>(id - 1);
      b.updates.push_back(AddPlace{Place{id, x + i, y, false}, f});
      for (const auto& pm : k.properties()) {
        const std::string v = hall && pm.name() == "appearance" ? "hallway" : pm.values()[rng.index(pm.numValues())];
        b.updates.push_back(GridBuilding::observation(id, pm.name(), v, 0.7));
      }
      ++id;
    }
    ObjectDetection d;
    d.place = first;
    d.objectClass = "computer";
    d.count = rng.index(3);
    b.updates.push_back(DetectObject{d});
    return first;
  };
  auto door = [&](PlaceId from, double x, double y) {
    b.updates.push_back(AddPlace{Place{id, x, y, true}, from});
    return id++;
  };
  PlaceId prevHall = 0;
  for (int h = 0; h < 10; ++h) {
    const PlaceId hall = area(10.0 * h, 0, std::nullopt, true);
    if (h > 0) {
      const PlaceId d = door(prevHall + 2, 10.0 * h - 1, 0);
      b.updates.push_back(AddEdge{d, hall});
    }
    prevHall = hall;
    PlaceId prevRoom = 0;
    for (int r = 0; r < 9; ++r) {
      const PlaceId d = door(hall + static_cast<PlaceId>(r % 3), 10.0 * h + r, 1);
      const PlaceId room = area(10.0 * h + r, 2.0 + r, d, false);
      b.roomPlaces.push_back(room);
      if (r % 3 == 2 && prevRoom) {
        const PlaceId d2 = door(prevRoom + 2, 10.0 * h + r, 3);
        b.updates.push_back(AddEdge{d2, room});
      }
      prevRoom = room;
    }
  }
  b.nextId = id;
  return b;
}

ConceptualMapParams& mapParams() {
  static ConceptualMapParams p;
  return p;
}

ConceptualMap& builtMap() {
  static ConceptualMap* m = [] {
    auto* cm = new ConceptualMap(kb().knowledge(), mapParams());
    cm->applyAll(building().updates);
    return cm;
  }();
  return *m;
}

void BM_EvidenceUpdate(benchmark::State& state) {
  ConceptualMap& m = builtMap();
  const Building b = building();
  SeededRandom rng(11);
  const auto& apps = kb().knowledge().property("appearance").values();
  for (auto _ : state) {
    const PlaceId p = b.roomPlaces[rng.index(b.roomPlaces.size())];
    const UpdateReport r = m.apply(GridBuilding::observation(p, "appearance", apps[rng.index(apps.size())], 0.6));
    benchmark::DoNotOptimize(r);
  }
  state.counters["areas"] = static_cast<double>(m.areas().size());
  state.counters["bp_passes"] = static_cast<double>(m.result().iterations);
}

void BM_StructuralUpdate(benchmark::State& state) {
  // A new room behind a new door (one update: the area and its link appear), then its
  // removal (the area and link go): two structural updates per iteration.
  ConceptualMap& m = builtMap();
  const Building b = building();
  SeededRandom rng(12);
  PlaceId id = b.nextId + 1000;
  double structuralMs = 0, bpMs = 0;
  std::size_t structural = 0;
  auto note = [&](const UpdateReport& r) {
    if (r.kind != UpdateReport::Kind::Structural) return;
    structuralMs += r.milliseconds;
    bpMs += r.bpMilliseconds;
    ++structural;
  };
  for (auto _ : state) {
    const PlaceId at = b.roomPlaces[rng.index(b.roomPlaces.size())];
    const PlaceId d = id++, p = id++;
    note(m.apply(AddPlace{Place{d, 0, -1, true}, at}));  // a door alone links nothing yet
    note(m.apply(AddPlace{Place{p, 0, -2, false}, d}));  // new area + link
    note(m.apply(RemovePlace{p}));                        // area and link gone
    note(m.apply(RemovePlace{d}));
  }
  state.counters["areas"] = static_cast<double>(m.areas().size());
  state.counters["ms_per_structural_update"] = structural ? structuralMs / static_cast<double>(structural) : 0.0;
  state.counters["of_which_bp_ms"] = structural ? bpMs / static_cast<double>(structural) : 0.0;
}

void BM_FullRebuild(benchmark::State& state) {
  ConceptualMap& m = builtMap();
  for (auto _ : state) benchmark::DoNotOptimize(m.rebuild());
}

void BM_FullGraphColdBP(benchmark::State& state) {
  ConceptualMap& m = builtMap();
  for (auto _ : state) {
    const ConceptualMapGraph g = ConceptualMapGraph::build(kb().knowledge(), m.state(), m.params().graph);
    benchmark::DoNotOptimize(LoopyBP(g.graph(), m.params().bp).run());
  }
}

void BM_GroundShippedModelsAndRunBP(benchmark::State& state) {
  ConceptualMap& m = builtMap();
  for (auto _ : state) {
    const dsl::GroundModel g = ConceptualMapGrounding::ground(kb().knowledge(), m.state());
    LoopyBPParams p = m.params().bp;
    benchmark::DoNotOptimize(LoopyBP(g.graph, p).run());
  }
}

BENCHMARK(BM_EvidenceUpdate)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StructuralUpdate)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FullRebuild)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FullGraphColdBP)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GroundShippedModelsAndRunBP)->Unit(benchmark::kMillisecond);

class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      double ms = r.GetAdjustedRealTime();  // in the run's unit (ms)
      if (auto it = r.counters.find("ms_per_structural_update"); it != r.counters.end()) ms = it->second;
      perUpdateMs[r.benchmark_name()] = ms;
    }
    ConsoleReporter::ReportRuns(runs);
  }
  std::map<std::string, double> perUpdateMs;
};

int accuracyOverSeeds(int n) {
  const auto& k = kb().knowledge();
  const FloorPlan plan = MapDemo::floorPlan(k);
  const SensorModel sensors = MapDemo::sensors(k);
  std::vector<double> acc;
  std::vector<double> medians;
  for (int s = 1; s <= n; ++s) {
    MapDemoParams p;
    p.seed = static_cast<std::uint64_t>(s);
    const MapDemoResult r = MapDemo::run(k, plan, sensors, p);
    acc.push_back(r.report.accuracy.value_or(0.0));
    medians.push_back(r.report.medianUpdateMs());
    std::cout << "seed " << s << ": accuracy " << std::fixed << std::setprecision(4) << acc.back() << " ("
              << r.report.areas.size() << " areas), median update " << std::setprecision(3) << medians.back()
              << " ms, max " << r.report.maxUpdateMs() << " ms\n";
  }
  std::vector<double> sorted = acc;
  std::sort(sorted.begin(), sorted.end());
  double mean = 0;
  for (double a : acc) mean += a / static_cast<double>(acc.size());
  std::cout << "accuracy over " << n << " seeds: min " << sorted.front() << ", median " << sorted[sorted.size() / 2]
            << ", mean " << mean << ", max " << sorted.back() << "\n";
  return 0;
}

}  // namespace
}  // namespace loci

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], "--accuracy-seeds=", 17) == 0) return loci::accuracyOverSeeds(std::atoi(argv[i] + 17));
    // Variations of the BP settings, to compare schedules and tolerances.
    if (std::strncmp(argv[i], "--bp-schedule=", 14) == 0) {
      const auto s = loci::parseBPSchedule(argv[i] + 14);
      if (!s) {
        std::cerr << "bench_conceptual_map: unknown schedule '" << (argv[i] + 14)
                  << "' (parallel, sequential, random, residual)\n";
        return 2;
      }
      loci::mapParams().bp.schedule = *s;
    }
    if (std::strncmp(argv[i], "--bp-tol=", 9) == 0) loci::mapParams().bp.tolerance = std::atof(argv[i] + 9);
  }
  benchmark::Initialize(&argc, argv);
  loci::RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  const auto& t = reporter.perUpdateMs;
  auto get = [&](const std::string& n) {
    auto it = t.find(n);
    return it == t.end() ? 0.0 : it->second;
  };
  const double ev = get("BM_EvidenceUpdate"), st = get("BM_StructuralUpdate"), fr = get("BM_FullRebuild"),
               fg = get("BM_FullGraphColdBP"), gr = get("BM_GroundShippedModelsAndRunBP");
  std::cout << std::fixed << std::setprecision(3) << "\nper update on " << loci::builtMap().areas().size()
            << " areas: evidence " << ev << " ms, structural " << st << " ms; baselines: rebuild " << fr
            << " ms, full graph + cold BP " << fg << " ms, grounding the shipped models + cold BP " << gr << " ms\n";
  auto ratio = [](double a, double b) { return b > 0 ? a / b : 0.0; };
  if (ev > 0 && st > 0) {
    std::cout << "rebuild / evidence: " << ratio(fr, ev) << "x, rebuild / structural: " << ratio(fr, st)
              << "x, full graph / structural: " << ratio(fg, st) << "x, grounding / evidence: " << ratio(gr, ev)
              << "x\n";
    const double worst = std::max(ev, st);
    std::cout << "target < 5 ms per update: " << (worst < 5.0 ? "met" : "NOT met") << " (slowest kind " << worst
              << " ms)\n";
  }
  return 0;
}
