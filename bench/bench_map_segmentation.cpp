// Cost of keeping the map segmented, per instance update, on a building of N rooms off
// one long hallway (each room a 2 x 3 grid behind a door place): the incremental apply of
// one more place (BM_ApplyAddPlace, MapState's local fast path) and a door marked and
// unmarked (BM_ToggleDoor, two full re-segmentations) against segmenting the whole map
// from scratch (BM_SegmentFromScratch, the baseline, same map). Run:
//   build/bench/bench_map_segmentation --benchmark_filter=/100
// and read the ratio of the two times.
#include <benchmark/benchmark.h>

#include "kb/instance/map_segmenter.h"
#include "kb/instance/map_state.h"

namespace {

using namespace loci;

std::vector<InstanceUpdate> building(std::size_t rooms) {
  std::vector<InstanceUpdate> us;
  PlaceId next = 1;
  std::optional<PlaceId> prevHall;
  for (std::size_t r = 0; r < rooms; ++r) {
    const PlaceId hall = next++;
    us.emplace_back(AddPlace{Place{hall, 2.0 * r, 0, false}, prevHall});
    prevHall = hall;
    const PlaceId door = next++;
    us.emplace_back(AddPlace{Place{door, 2.0 * r, 1.5, true}, hall});
    PlaceId grid[2][3];
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 3; ++j) grid[i][j] = next++;
    for (int i = 0; i < 2; ++i)
      for (int j = 0; j < 3; ++j) {
        const std::optional<PlaceId> from = (i == 0 && j == 0) ? std::optional<PlaceId>(door)
                                            : j > 0           ? std::optional<PlaceId>(grid[i][j - 1])
                                                              : std::optional<PlaceId>(grid[i - 1][j]);
        us.emplace_back(AddPlace{Place{grid[i][j], 2.0 * r + j, 3.0 + i, false}, from});
      }
  }
  return us;
}

void BM_SegmentFromScratch(benchmark::State& state) {
  MapState m;
  m.applyAll(building(static_cast<std::size_t>(state.range(0))));
  for (auto _ : state) {
    AreaId next = 0;
    auto r = MapSegmenter::segment(m.instance(), MapSegmentation(), next);
    benchmark::DoNotOptimize(r);
  }
  state.counters["areas"] = static_cast<double>(m.segmentation().areas().size());
  state.counters["places"] = static_cast<double>(m.instance().numPlaces());
}

// One more place reached from a room place (the exploration's usual update), spread over
// the rooms round-robin so that the map stays about the same size.
void BM_ApplyAddPlace(benchmark::State& state) {
  const std::size_t rooms = static_cast<std::size_t>(state.range(0));
  MapState m;
  m.applyAll(building(rooms));
  PlaceId id = 1000000;
  std::size_t r = 0;
  for (auto _ : state) {
    const PlaceId from = static_cast<PlaceId>(3 + 8 * r);  // the room's first grid place
    auto c = m.apply(AddPlace{Place{id++, 0, 0, false}, from});
    benchmark::DoNotOptimize(c);
    r = (r + 1) % rooms;
  }
}

// Marking a place of a room a door and back: two full re-segmentations.
void BM_ToggleDoor(benchmark::State& state) {
  MapState m;
  m.applyAll(building(static_cast<std::size_t>(state.range(0))));
  for (auto _ : state) {
    auto a = m.apply(MarkDoor{4, true});
    auto b = m.apply(MarkDoor{4, false});
    benchmark::DoNotOptimize(a);
    benchmark::DoNotOptimize(b);
  }
}

BENCHMARK(BM_SegmentFromScratch)->Arg(10)->Arg(100)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ApplyAddPlace)->Arg(10)->Arg(100)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ToggleDoor)->Arg(10)->Arg(100)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
