// Scenes at building scale (issue 11): tables and shelves with piles of books and open
// boxes (sim/building_scenes.h, a tenth of the objects also observed) of 30, 100, 300
// and 1,000 objects, built so that the exact MAP is known.
//
// Stage times in this process: reading the perception JSON, perception with the broad
// phase (perceiveSparse), the exact forest enumeration by independent components
// (SpatialWorldEnumeration, sparse convention), and SceneReasoner::run (split into
// components, each grounded and solved alone), whose MAP is checked against the world
// the scene was built as. Whole process: `loci perceive FILE --json` and
// `loci scene FILE --json`, the file written first, timed as commands (median wall
// time of R runs and the largest peak memory, by /usr/bin/time), for this build's loci
// and a baseline loci (e.g. main's, /work/main/build/cli/loci) in the same run, with
// their ratio. A command that fails or passes the time limit is reported so.
//   build/bench/bench_scene_scale [--baseline PATH] [--limit SECONDS] [--repeat R]
//                                 [--baseline-scene-up-to M] [N ...]
// PATH defaults to $LOCI_BASELINE, else no baseline; SECONDS (per command, which also
// gets at most 3 GB of memory) to 60; R to 3; the baseline's `loci scene` runs on
// scenes of at most M objects (default 100: main grounds the whole scene, which passes
// any limit beyond that).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "engine/base/stopwatch.h"
#include "perception/perceive_relations.h"
#include "perception/perception_json.h"
#include "scene/scene_reasoner.h"
#include "scene/spatial_components.h"
#include "scene/spatial_world_enumeration.h"
#include "sim/building_scenes.h"

namespace {

struct Run {
  double seconds = 0.0;
  double peakMB = 0.0;
  int status = 0;  // the command's exit status (124: passed the time limit; -1: not run)
};

Run timeOnce(const std::string& binary, const std::string& args, double limit) {
  // At most 3 GB of address space: the whole grounding of a large scene grows fast.
  const std::string out = "/tmp/loci_bench_scene_scale.time";
  const std::string cmd = "ulimit -v 3000000; /usr/bin/time -f '%e %M' -o " + out + " timeout " +
                          std::to_string(limit) + " " + binary + " " + args + " > /dev/null 2>&1";
  const loci::Stopwatch clock;
  const int raw = std::system(cmd.c_str());
  Run r{clock.seconds(), 0.0, WIFEXITED(raw) ? WEXITSTATUS(raw) : 1};
  double wall = 0.0, kb = 0.0;
  if (std::FILE* f = std::fopen(out.c_str(), "r")) {
    char line[256];
    while (std::fgets(line, sizeof line, f))  // a failing command's status line comes first
      if (std::sscanf(line, "%lf %lf", &wall, &kb) == 2) r.seconds = wall, r.peakMB = kb / 1024.0;
    std::fclose(f);
  }
  return r;
}

// The median wall time and the largest peak memory of `repeat` runs (one when the
// first fails or passes the limit).
Run timeCommand(const std::string& binary, const std::string& args, double limit, int repeat) {
  std::vector<Run> runs{timeOnce(binary, args, limit)};
  while (runs.front().status == 0 && static_cast<int>(runs.size()) < repeat) runs.push_back(timeOnce(binary, args, limit));
  std::sort(runs.begin(), runs.end(), [](const Run& a, const Run& b) { return a.seconds < b.seconds; });
  Run m = runs[runs.size() / 2];
  for (const Run& r : runs) m.peakMB = std::max(m.peakMB, r.peakMB);
  return m;
}

std::string show(const Run& r) {
  char buf[64];
  if (r.status == -1) return "not run";
  if (r.status == 124) std::snprintf(buf, sizeof buf, "> %.0f s", r.seconds);
  else if (r.status != 0) std::snprintf(buf, sizeof buf, "fails %.2f s", r.seconds);
  else std::snprintf(buf, sizeof buf, "%.3f s %.0fM", r.seconds, r.peakMB);
  return buf;
}

std::string ratio(const Run& base, const Run& mine) {
  if (base.status == 0 && mine.status == 0) return std::to_string(base.seconds / mine.seconds).substr(0, 6) + "x";
  if (base.status == 124 && mine.status == 0) return "> " + std::to_string(base.seconds / mine.seconds).substr(0, 6) + "x";
  return "-";
}

// Objects whose MAP On / In landmarks differ from the built world.
std::size_t mapMismatches(const loci::Scene& s, const loci::testing::BuildingScene& b, const loci::RelationValues& map) {
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < s.objects.size(); ++i) index[s.objects[i].id] = i;
  std::size_t bad = 0;
  for (std::size_t k = 0; k < b.ids.size(); ++k) {
    const std::size_t x = index.at(b.ids[k]);
    if (s.objects[x].base) continue;
    bool ok = true;
    for (const auto& e : map.row(x)) {
      const std::string& id = s.objects[e.landmark].id;
      if (e.has(loci::SpatialRelation::On) != (id == b.support[k])) ok = false;
      if (e.has(loci::SpatialRelation::In) != (id == b.container[k])) ok = false;
    }
    if (!map.get(loci::SpatialRelation::On, x, index.at(b.support[k]))) ok = false;
    bad += ok ? 0 : 1;
  }
  return bad;
}

}  // namespace

int main(int argc, char** argv) {
  std::string baseline = std::getenv("LOCI_BASELINE") ? std::getenv("LOCI_BASELINE") : "";
  double limit = 60.0;
  int repeat = 3;
  std::size_t baselineSceneUpTo = 100;
  bool perceiveOnly = false;
  std::vector<std::size_t> sizes;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--baseline" && i + 1 < argc) baseline = argv[++i];
    else if (a == "--limit" && i + 1 < argc) limit = std::atof(argv[++i]);
    else if (a == "--repeat" && i + 1 < argc) repeat = std::max(1, std::atoi(argv[++i]));
    else if (a == "--baseline-scene-up-to" && i + 1 < argc) baselineSceneUpTo = std::strtoul(argv[++i], nullptr, 10);
    else if (a == "--perceive-only") perceiveOnly = true;
    else sizes.push_back(static_cast<std::size_t>(std::atol(a.c_str())));
  }
  if (sizes.empty()) sizes = {30, 100, 300, 1000};
  const std::string mine = LOCI_CLI;
  std::printf("loci: %s\nbaseline: %s\nmedian of %d runs\n\n", mine.c_str(),
              baseline.empty() ? "(none)" : baseline.c_str(), repeat);
  std::printf("%6s %5s | %7s %7s %6s %5s %7s %7s %6s | %-14s %-14s %-8s | %-14s %-14s %-8s\n", "objs", "obs", "read",
              "perceiv", "pairs", "comps", "enumer", "reason", "MAPerr", "perceive", "base", "ratio", "scene", "base",
              "ratio");
  for (std::size_t n : sizes) {
    const auto b = loci::testing::buildingScene(n);
    const std::string file = "/tmp/loci_bench_scene_scale_" + std::to_string(n) + ".json";
    std::ofstream(file) << b.perception.dump();
    loci::Stopwatch clock;
    const loci::Scene s = loci::loadPerceptionFile(file);
    const double read = clock.seconds();
    clock.restart();
    const auto perceived = loci::perceiveSparse(s);
    const double perceive = clock.seconds();
    std::vector<bool> base;
    for (const auto& o : s.objects) base.push_back(o.base);
    loci::SpatialWorldEnumerationParams ep;
    ep.unlisted = loci::UnlistedPairs::Zero;
    clock.restart();
    const loci::SpatialWorlds w = loci::SpatialWorldEnumeration::run(base, perceived, ep);
    const double enumerate = clock.seconds();
    double reasonSeconds = 0.0;
    std::size_t bad = mapMismatches(s, b, w.map);
    if (!perceiveOnly) {
      clock.restart();
      const loci::SceneReasoning r = loci::SceneReasoner().runSparse(s, perceived);
      reasonSeconds = clock.seconds();
      bad += r.feasible ? mapMismatches(s, b, r.mapWorld) : s.objects.size();
    }
    const std::size_t comps = loci::spatialComponents(base, perceived).size();
    const Run p = timeCommand(mine, "perceive " + file + " --json", limit, repeat);
    const Run sc = perceiveOnly ? Run{0, 0, -1} : timeCommand(mine, "scene " + file + " --json", limit, repeat);
    Run pb{0, 0, -1}, sb{0, 0, -1};
    if (!baseline.empty()) {
      pb = timeCommand(baseline, "perceive " + file + " --json", limit, repeat);
      if (!perceiveOnly && n <= baselineSceneUpTo) sb = timeCommand(baseline, "scene " + file + " --json", limit, repeat);
    }
    std::printf("%6zu %5zu | %6.3fs %6.3fs %6zu %5zu %6.3fs %6.3fs %6zu | %-14s %-14s %-8s | %-14s %-14s %-8s\n",
                s.objects.size(), b.observed, read, perceive, perceived.size(), comps, enumerate, reasonSeconds, bad,
                show(p).c_str(), show(pb).c_str(), ratio(pb, p).c_str(), show(sc).c_str(), show(sb).c_str(),
                ratio(sb, sc).c_str());
    std::fflush(stdout);
  }
  std::printf("\npairs: perceived entries listed (the rest are geometric zeros); comps: independent components;\n"
              "enumer: exact enumeration by components; reason: SceneReasoner::runSparse (split, ground, solve);\n"
              "MAPerr: objects whose MAP support/container differs from the built world (enumeration and reasoner);\n"
              "commands: median wall time, peak memory (MB); ratio: baseline time / this build's time for the same\n"
              "command (> : the baseline timed out).\n");
  return 0;
}
