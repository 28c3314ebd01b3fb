// Conceptual-map update latency at building scale (issue 11): a grid of rooms joined by
// doors at 100, 1,000 and 10,000 areas, each update kind timed by the map's own
// UpdateReport (MapState's work included), as median, p95 and max over a seeded random
// sequence. A small main, so that the same source builds against another checkout's
// libraries (the baseline: main's code, run in the same command; see
// docs/conceptual-map.md, "At building scale").
//
//   build/bench/bench_map_scale [--areas=100,1000,10000] [--updates=200]
//   build/bench/bench_map_scale --areas=10000 --write-instances=/tmp/map10k.json
//   build/bench/bench_map_scale --baseline=OTHER_BINARY   # then runs OTHER_BINARY with the
//       same sizes and prints the ratios of the medians (baseline / this build)
//   build/bench/bench_map_scale --baseline="build/bench/bench_map_scale --rebuild"
//       the same build with structural updates rebuilt instead of edited in place
//       (ConceptualMapParams::inPlaceStructure off) as the baseline
//
// The building: sim/grid_building.h (a grid of rooms of 3 places, doors between
// neighbours, an observation of every property at every place). The kinds, each on a
// random room:
//   observation  one new appearance observation (evidence update)
//   detection    one new count report (evidence update)
//   new place    a place reached from one of the room's places (it joins the area)
//   door mark    the room's middle place marked a door (the room splits in two), then
//                unmarked (they merge back): two structural updates per round
//   new room     a door and a room behind it, then both removed: two structural updates
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "engine/base/seeded_random.h"
#include "engine/base/stopwatch.h"
#include "kb/instance/instance_json.h"
#include "map/conceptual_map.h"
#include "sim/grid_building.h"
#include "sim/map_demo.h"

namespace loci {
namespace {

const KnowledgeBase& kb() {
  static const KnowledgeBase k = MapDemo::knowledgeBase();
  return k;
}

using Grid = GridBuilding;

Grid grid(std::size_t areas) {
  GridBuildingParams p;
  p.rooms = areas;
  return GridBuilding::make(kb().knowledge(), p);
}

struct Stats {
  double median = 0, p95 = 0, max = 0;
};

Stats stats(std::vector<double> ms) {
  Stats s;
  if (ms.empty()) return s;
  std::sort(ms.begin(), ms.end());
  s.median = ms[ms.size() / 2];
  s.p95 = ms[std::min(ms.size() - 1, static_cast<std::size_t>(std::ceil(0.95 * static_cast<double>(ms.size()))) - 1)];
  s.max = ms.back();
  return s;
}

// The medians per (areas, kind), also printed as "#median AREAS KIND MS" lines that a
// --baseline run of another build reads back.
using Medians = std::map<std::pair<std::size_t, std::string>, double>;

void runSize(std::size_t areas, std::size_t rounds, bool rebuild, Medians& medians) {
  const Grid g = grid(areas);
  ConceptualMapParams mp;
  mp.inPlaceStructure = !rebuild;
  ConceptualMap m(kb().knowledge(), mp);
  const Stopwatch clock;
  m.applyAll(g.updates);
  const double buildMs = clock.milliseconds();
  const auto& apps = kb().knowledge().property("appearance").values();
  SeededRandom rng(11);
  PlaceId id = g.nextId + 1000;
  std::vector<double> observation, detect, place, door, room, bpShare, passes;
  auto timed = [&](std::vector<double>& into, const UpdateReport& r) {
    into.push_back(r.milliseconds);
    if (r.milliseconds > 0) bpShare.push_back(r.bpMilliseconds / r.milliseconds);
    passes.push_back(static_cast<double>(r.iterations));
  };
  auto room0 = [&] { return g.firstPlace[rng.index(g.firstPlace.size())]; };
  for (std::size_t r = 0; r < rounds; ++r) {
    timed(observation, m.apply(GridBuilding::observation(room0() + 1, "appearance", apps[rng.index(apps.size())], 0.6)));
    timed(detect, m.apply(GridBuilding::countReport(room0(), "computer", rng.index(3))));
    const PlaceId from = room0();
    timed(place, m.apply(AddPlace{Place{id++, 0, -1, false}, from}));
    const PlaceId mid = room0() + 1;
    timed(door, m.apply(MarkDoor{mid, true}));
    timed(door, m.apply(MarkDoor{mid, false}));
    const PlaceId d = id++, p = id++;
    m.apply(AddPlace{Place{d, 0, -1, true}, room0()});  // a door alone links nothing yet
    timed(room, m.apply(AddPlace{Place{p, 0, -2, false}, d}));
    timed(room, m.apply(RemovePlace{p}));
    m.apply(RemovePlace{d});
  }
  std::cout << std::fixed << std::setprecision(3) << m.areas().size() << " areas, " << m.categoryGraph().links().size()
            << " links; initial batch " << buildMs << " ms\n";
  auto line = [&](const char* kind, const std::vector<double>& ms) {
    const Stats s = stats(ms);
    medians[{areas, kind}] = s.median;
    std::cout << "  " << std::left << std::setw(12) << kind << std::right << " median " << std::setw(9) << s.median
              << " ms  p95 " << std::setw(9) << s.p95 << " ms  max " << std::setw(9) << s.max << " ms  (" << ms.size()
              << ")\n";
  };
  line("observation", observation);
  line("detection", detect);
  line("new place", place);
  line("door mark", door);
  line("new room", room);
  std::cout << "  of which BP (median share) " << stats(bpShare).median << ", BP passes median " << stats(passes).median
            << " max " << stats(passes).max << "\n";
  double worst = 0;
  for (const auto* v : {&observation, &detect, &place, &door, &room}) worst = std::max(worst, stats(*v).median);
  std::cout << "  target < 5 ms (median of every kind): " << (worst < 5.0 ? "met" : "NOT met") << "\n";
}

std::vector<std::size_t> sizes(const char* list) {
  std::vector<std::size_t> out;
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(static_cast<std::size_t>(std::stoul(item)));
  return out;
}

}  // namespace
}  // namespace loci

int main(int argc, char** argv) {
  std::vector<std::size_t> areas = {100, 1000, 10000};
  std::size_t rounds = 200;
  std::string instances, baseline;
  bool rebuild = false;
  try {
    for (int i = 1; i < argc; ++i) {
      if (std::strncmp(argv[i], "--areas=", 8) == 0) areas = loci::sizes(argv[i] + 8);
      else if (std::strncmp(argv[i], "--updates=", 10) == 0) rounds = std::stoul(argv[i] + 10);
      else if (std::strncmp(argv[i], "--write-instances=", 18) == 0) instances = argv[i] + 18;
      else if (std::strncmp(argv[i], "--baseline=", 11) == 0) baseline = argv[i] + 11;
      else if (std::strcmp(argv[i], "--rebuild") == 0) rebuild = true;
      else throw std::invalid_argument(argv[i]);
    }
  } catch (const std::exception&) {
    std::cerr << "usage: bench_map_scale [--areas=N,N,...] [--updates=N] [--write-instances=FILE] [--baseline=BINARY] [--rebuild]\n";
    return 2;
  }
  if (!instances.empty()) {
    // The instance file of the first size, for `loci map run --timings`.
    const loci::Grid g = loci::grid(areas.at(0));
    std::ofstream(instances) << loci::instanceToJson(loci::instanceFromUpdates(g.updates)).dump() << "\n";
    std::cout << "wrote " << instances << " (" << g.firstPlace.size() << " rooms)\n";
    return 0;
  }
  loci::Medians mine;
  for (std::size_t n : areas) loci::runSize(n, rounds, rebuild, mine);
  for (const auto& [key, ms] : mine) std::cout << "#median " << key.first << " " << key.second << " " << ms << "\n";
  if (baseline.empty()) return 0;
  // The same sizes and updates with the other build, read back from its #median lines.
  std::string list;
  for (std::size_t n : areas) list += (list.empty() ? "" : ",") + std::to_string(n);
  const std::string cmd = baseline + " --areas=" + list + " --updates=" + std::to_string(rounds);
  std::cout << "baseline: " << cmd << "\n" << std::flush;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  if (!pipe) {
    std::cerr << "bench_map_scale: cannot run the baseline\n";
    return 1;
  }
  loci::Medians base;
  char buf[512];
  while (std::fgets(buf, sizeof buf, pipe.get())) {
    std::istringstream in(buf);
    std::string tag, kind, word;
    std::size_t n = 0;
    double ms = 0;
    if (!(in >> tag) || tag != "#median" || !(in >> n >> kind)) continue;
    while (in >> word) {  // kinds may be two words ("new place")
      std::istringstream num(word);
      if (num >> ms && num.eof()) break;
      kind += " " + word;
    }
    base[{n, kind}] = ms;
  }
  std::cout << "median per update, baseline / this build:\n";
  for (const auto& [key, ms] : mine) {
    const auto it = base.find(key);
    if (it == base.end()) continue;
    std::cout << "  " << std::setw(6) << key.first << " areas  " << std::left << std::setw(12) << key.second
              << std::right << std::fixed << std::setprecision(3) << std::setw(10) << it->second << " ms -> "
              << std::setw(9) << ms << " ms  " << std::setprecision(1) << (ms > 0 ? it->second / ms : 0.0) << "x\n";
  }
  return 0;
}
