// Time of the geometric perception of a scene (perceiveRelations: ON and IN for every
// ordered pair with a non-base trajector) for scenes of 3 to 30 objects: a table (base)
// with rows of books, every third one carrying a cup, every fifth an open box.
// Baseline in the same run: BM_PairDistance, one signed distance between two boxes.
// Also the inverse densities over 10^3 and 20^3 grids.
#include <benchmark/benchmark.h>

#include "geometry/world_shape.h"
#include "perception/perceive_relations.h"
#include "perception/relation_density.h"

namespace {

using loci::GeometrySpec;
using loci::Pose;
using loci::Scene;
using loci::SceneObject;

SceneObject object(const std::string& id, GeometrySpec g, const Eigen::Vector3d& p, bool base = false) {
  SceneObject o;
  o.id = id;
  o.base = base;
  o.geometry = std::move(g);
  Pose pose;
  pose.position = p;
  o.pose = pose;
  return o;
}

GeometrySpec openBox() {
  const double t = 0.01;
  return GeometrySpec::compound({loci::boxCorners({0.3, 0.3, t}, {0, 0, t / 2}),
                                 loci::boxCorners({t, 0.3, 0.15}, {0.145, 0, 0.085}),
                                 loci::boxCorners({t, 0.3, 0.15}, {-0.145, 0, 0.085}),
                                 loci::boxCorners({0.28, t, 0.15}, {0, 0.145, 0.085}),
                                 loci::boxCorners({0.28, t, 0.15}, {0, -0.145, 0.085})});
}

Scene tableScene(std::size_t n) {
  Scene s;
  s.objects.push_back(object("table", GeometrySpec::box({4, 4, 0.05}), {0, 0, 0.7}, true));
  const double top = 0.725;
  std::size_t k = 0;
  while (s.objects.size() < n) {
    const Eigen::Vector3d at(-1.8 + 0.4 * static_cast<double>(k % 10), -1.8 + 0.4 * static_cast<double>(k / 10), top);
    if (k % 5 == 4) {
      s.objects.push_back(object("box" + std::to_string(k), openBox(), at));
    } else {
      s.objects.push_back(object("book" + std::to_string(k), GeometrySpec::box({0.2, 0.15, 0.03}), at + Eigen::Vector3d(0, 0, 0.015)));
      if (k % 3 == 0 && s.objects.size() < n)
        s.objects.push_back(object("cup" + std::to_string(k), GeometrySpec::box({0.08, 0.08, 0.1}), at + Eigen::Vector3d(0, 0, 0.08)));
    }
    ++k;
  }
  return s;
}

void BM_PairDistance(benchmark::State& state) {
  const auto a = loci::WorldShape::place(GeometrySpec::box({0.2, 0.15, 0.03}), Pose{});
  Pose p;
  p.position = {0.05, 0.02, 0.1};
  const auto b = loci::WorldShape::place(GeometrySpec::box({0.4, 0.3, 0.05}), p);
  for (auto _ : state) benchmark::DoNotOptimize(loci::shapeDistance(a, b));
}
BENCHMARK(BM_PairDistance);

void BM_PerceiveRelations(benchmark::State& state) {
  const Scene s = tableScene(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(loci::perceiveRelations(s));
  state.counters["pairs"] = static_cast<double>((s.objects.size() - 1) * (s.objects.size() - 1));
}
BENCHMARK(BM_PerceiveRelations)->Arg(3)->Arg(5)->Arg(10)->Arg(20)->Arg(30)->Unit(benchmark::kMillisecond);

// Inverse use: ON and IN densities of a 10 cm cube over an n^3 grid around an open box
// standing on nothing (the landmark), bounds 0.6 x 0.6 x 0.4 m.
void BM_RelationDensity(benchmark::State& state, loci::SpatialRelation relation) {
  const auto landmark = loci::WorldShape::place(openBox(), Pose{});
  loci::DensityGrid grid;
  grid.lower = {-0.3, -0.3, -0.1};
  grid.upper = {0.3, 0.3, 0.3};
  const auto n = static_cast<std::size_t>(state.range(0));
  grid.resolution = {n, n, n};
  const GeometrySpec cube = GeometrySpec::box({0.1, 0.1, 0.1});
  for (auto _ : state)
    benchmark::DoNotOptimize(loci::relationDensity(relation, cube, Eigen::Quaterniond::Identity(), landmark, grid));
  state.counters["cells"] = static_cast<double>(grid.size());
}
BENCHMARK_CAPTURE(BM_RelationDensity, On, loci::SpatialRelation::On)->Arg(10)->Arg(20)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RelationDensity, In, loci::SpatialRelation::In)->Arg(10)->Arg(20)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
