// Object search geometry in a 10 x 8 x 2.5 m room at a 10 cm grid (100 x 80 x 25 cells)
// with 500 candidate views (seeded, reachable floor, camera at 1.4 m, 3 m range):
//  - per-view coverage: ViewCoverage over the whole room (a uniform "book somewhere in
//    the room" density, the worst case) against the baseline of testing every cell
//    centre for every view, both per view, in the same run;
//  - one strategy evaluation (density, coverage, greedy views to 70%, tour, costs) for
//    a direct strategy (book in the room), the mixed density (book at the height of an
//    unlocated table) and the indirect strategy (table, then book on it);
//  - the ON density of the book around a located table alone.
//   build/bench/bench_search_views
#include <benchmark/benchmark.h>

#include "search/strategy_evaluator.h"
#include "search/view_coverage.h"
#include "search/view_sampler.h"

namespace {

using namespace loci;

struct World {
  SearchRegion region = SearchRegion::room(
      "room", 10.0, 8.0, 2.5,
      {{"bookcase", {0.0, 3.0, 0.0}, {0.4, 4.5, 2.0}, true}, {"desk", {6.0, 6.5, 0.0}, {8.0, 7.3, 0.75}, false}});
  DensityGrid grid = region.grid(0.1);
  std::vector<ViewCone> views = sample();
  ChainObject book = object("book", GeometrySpec::box({0.2, 0.15, 0.04}), RoomPlacement::anywhere());
  ChainObject table = object("table", GeometrySpec::box({1.6, 0.8, 0.75}), RoomPlacement::floor());

  std::vector<ViewCone> sample() const {
    ViewSamplerParams p;
    p.count = 500;
    p.seed = 1;
    return ViewSampler(p).sample(region);
  }
  static ChainObject object(std::string id, GeometrySpec g, RoomPlacement placement) {
    ChainObject o;
    o.id = std::move(id);
    o.geometry = std::move(g);
    o.placement = placement;
    return o;
  }
  SearchStrategy strategy(bool onTable, bool indirect) const {
    SearchStrategy s;
    s.configuration.id = onTable ? "book ON table IN room" : "book IN room";
    s.configuration.target = book;
    if (onTable) s.configuration.links = {{SpatialRelation::On, table}};
    if (indirect) s.searchFirst = {0};
    s.id = s.configuration.id;
    return s;
  }
};

const World& world() {
  static const World w;
  return w;
}

void BM_CoverageBruteForcePerView(benchmark::State& state) {
  const World& w = world();
  std::size_t covered = 0;
  for (auto _ : state)
    for (const auto& v : w.views) {
      const ViewCone::Frame f = v.frame();
      for (std::size_t c = 0; c < w.grid.size(); ++c) covered += f.covers(w.grid.cellCentre(c)) ? 1 : 0;
    }
  benchmark::DoNotOptimize(covered);
  state.counters["ms_per_view"] = benchmark::Counter(static_cast<double>(state.iterations() * w.views.size()),
                                                     benchmark::Counter::kIsRate | benchmark::Counter::kInvert,
                                                     benchmark::Counter::kIs1000);
}
BENCHMARK(BM_CoverageBruteForcePerView)->Unit(benchmark::kMillisecond);

void BM_CoveragePerView(benchmark::State& state) {
  const World& w = world();
  const StepDensityBuilder b(w.region, w.grid);
  const CellDensity d = b.inRoom(w.book).cells;
  std::size_t cells = 0;
  for (auto _ : state) {
    const ViewCoverage cov(d, w.views);
    for (std::size_t j = 0; j < cov.numViews(); ++j) cells += cov.cells(j).size();
  }
  state.counters["ms_per_view"] = benchmark::Counter(static_cast<double>(state.iterations() * w.views.size()),
                                                     benchmark::Counter::kIsRate | benchmark::Counter::kInvert,
                                                     benchmark::Counter::kIs1000);
  state.counters["cells_per_view"] = static_cast<double>(cells) / static_cast<double>(state.iterations() * w.views.size());
}
BENCHMARK(BM_CoveragePerView)->Unit(benchmark::kMillisecond);

void BM_Strategy(benchmark::State& state, bool onTable, bool indirect) {
  const World& w = world();
  const StrategyEvaluator e(w.region, w.grid, w.views);
  const SearchStrategy s = w.strategy(onTable, indirect);
  double views = 0, detection = 0;
  for (auto _ : state) {
    const StrategyEvaluation r = e.evaluate(s, {0.5, 0.5});
    views = 0;
    for (const auto& step : r.steps) views += static_cast<double>(step.views.size());
    detection = r.detection;
  }
  state.counters["views"] = views;
  state.counters["detection"] = detection;
}
BENCHMARK_CAPTURE(BM_Strategy, DirectBookInRoom, false, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Strategy, DirectBookOnUnlocatedTable, true, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Strategy, IndirectTableThenBook, true, true)->Unit(benchmark::kMillisecond);

void BM_OnDensityLocatedTable(benchmark::State& state) {
  const World& w = world();
  const StepDensityBuilder b(w.region, w.grid);
  ChainObject table = w.table;
  table.located = true;
  table.pose = Pose{};
  table.pose->position = {5.0, 4.0, 0.375};
  for (auto _ : state) benchmark::DoNotOptimize(b.chain(w.book, {{SpatialRelation::On, table}}));
}
BENCHMARK(BM_OnDensityLocatedTable)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
