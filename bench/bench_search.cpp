// The simulation of the object-search paper's sec. VI-A (search/simulation.h): 4 and 10
// rooms, 100 random priors each, depths 1 to 5, every policy (eq. 7, 8, 9 decomposed,
// exhaustive with eq. 8). Prints per policy and depth the mean and standard deviation of
// the expected cost and the planning time per action, the ratio of depth 3 to depth 1,
// the speed of the decomposed policies against exhaustive search in the same run, and
// whether the targets are met:
//   eq. (8) within 2% of exhaustive cost at depth 3 (at most 2% above it);
//   at least 10 times faster per action than the reference's figures (policies 0.2 ms
//   at depth 2 and 0.4 ms at depth 3 with 4 rooms, 500 ms at depth 5 with 10 rooms;
//   exhaustive 10 ms at depth 2 and 450 ms at depth 3 with 4 rooms);
//   10 rooms at depth 5 under 5 ms per action.
// Exhaustive search grows as A^depth (24 actions with 4 rooms, 66 with 10 at seed 1): it runs to
// --exhaustive4 (default 4) and --exhaustive10 (default 3); deeper rows are compared
// with the deepest exhaustive row instead.
//   build/bench/bench_search [--distributions N] [--seed S] [--exhaustive4 D] [--exhaustive10 D]
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "engine/base/stopwatch.h"
#include "search/simulation.h"

namespace {

using namespace loci::search;

struct Checks {
  int met = 0, missed = 0;
  void check(bool ok, const std::string& what) {
    std::printf("  [%s] %s\n", ok ? "met" : "MISSED", what.c_str());
    ++(ok ? met : missed);
  }
};

std::string fmt(const char* f, double a, double b = 0, double c = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a, b, c);
  return buf;
}

SimulationResult simulate(std::size_t rooms, std::size_t distributions, std::uint64_t seed, std::size_t exhaustive) {
  SimulationParams p;
  p.rooms = rooms;
  p.distributions = distributions;
  p.maxDepth = 5;
  p.seed = seed;
  p.exhaustiveMaxDepth = exhaustive;
  std::size_t shown = 0;
  p.progress = [&](std::size_t done, std::size_t total) {
    if (10 * done / total > shown) {
      shown = 10 * done / total;
      std::fprintf(stderr, "bench_search: %zu rooms, %zu%%\n", rooms, 10 * shown);
    }
  };
  const loci::Stopwatch clock;
  SimulationResult r = Simulation::run(p);
  std::printf("\n%zu rooms: %zu configurations, %zu actions, %zu priors (seed %llu), %.1f s\n", rooms,
              r.configurations, r.actions, distributions, static_cast<unsigned long long>(seed), clock.seconds());
  std::printf("  %-11s %5s %10s %9s %12s %12s %8s\n", "policy", "depth", "mean cost", "std", "ms/action", "cpu ms/act",
              "actions");
  for (const SimulationRow& row : r.rows)
    std::printf("  %-11s %5zu %10.1f %9.1f %12.4f %12.4f %8.1f\n", toString(row.policy).c_str(), row.depth, row.mean, row.stddev,
                row.msPerAction, row.cpuMsPerAction, row.meanActions);
  std::printf("  depth 3 / depth 1:");
  for (Policy pol : {Policy::Eq7, Policy::Eq8, Policy::Eq9, Policy::Exhaustive})
    if (r.find(pol, 1) && r.find(pol, 3))
      std::printf("  %s %.3f (%+.1f%%)", toString(pol).c_str(), r.find(pol, 3)->mean / r.find(pol, 1)->mean,
                  100 * (r.find(pol, 3)->mean / r.find(pol, 1)->mean - 1));
  std::printf("\n");
  return r;
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t distributions = 100, exhaustive4 = 4, exhaustive10 = 3;
  std::uint64_t seed = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--distributions" && i + 1 < argc) distributions = std::max(1, std::atoi(argv[++i]));
    else if (a == "--seed" && i + 1 < argc) seed = std::strtoull(argv[++i], nullptr, 10);
    else if (a == "--exhaustive4" && i + 1 < argc) exhaustive4 = std::max(1, std::atoi(argv[++i]));
    else if (a == "--exhaustive10" && i + 1 < argc) exhaustive10 = std::max(1, std::atoi(argv[++i]));
    else {
      std::printf("usage: %s [--distributions N] [--seed S] [--exhaustive4 D] [--exhaustive10 D]\n", argv[0]);
      return a == "--help" ? 0 : 1;
    }
  }
  const SimulationResult four = simulate(4, distributions, seed, exhaustive4);
  const SimulationResult ten = simulate(10, distributions, seed, exhaustive10);

  std::printf("\nspeed against exhaustive search in the same run (cpu ms per action, exhaustive / eq8):\n");
  for (const SimulationResult* r : {&four, &ten})
    for (std::size_t d = 1; d <= 5; ++d)
      if (const SimulationRow *e = r->find(Policy::Exhaustive, d), *q = r->find(Policy::Eq8, d); e && q)
        std::printf("  %2zu rooms depth %zu: %.4f / %.4f = %.1fx\n", r->rooms, d, e->cpuMsPerAction, q->cpuMsPerAction,
                    e->cpuMsPerAction / q->cpuMsPerAction);

  double load = -1;
  if (FILE* f = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(f, "%lf", &load) != 1) load = -1;
    std::fclose(f);
  }
  std::printf("\ntargets (times: CPU ms per action; wall-clock is in the tables, load average %.1f):\n", load);
  Checks c;
  for (const SimulationResult* r : {&four, &ten}) {
    const SimulationRow *q = r->find(Policy::Eq8, 3), *e = r->find(Policy::Exhaustive, 3);
    if (e)
      c.check(q->mean <= 1.02 * e->mean, fmt("%.0f rooms: eq8 at depth 3 at most 2%% above exhaustive: %.1f vs %.1f", double(r->rooms), q->mean, e->mean) +
                                             fmt(" (%+.2f%%)", 100 * (q->mean / e->mean - 1)));
  }
  const auto fast = [&](const SimulationResult& r, Policy p, std::size_t d, double reference) {
    if (const SimulationRow* row = r.find(p, d))
      c.check(row->cpuMsPerAction <= reference / 10,
              fmt("%.0f rooms, ", double(r.rooms)) + toString(p) +
                  fmt(" depth %.0f: %.4f ms per action <= %.4f (reference / 10)", double(d), row->cpuMsPerAction,
                      reference / 10) +
                  fmt(", wall %.4f", row->msPerAction));
  };
  for (Policy p : {Policy::Eq7, Policy::Eq8, Policy::Eq9}) {
    fast(four, p, 2, 0.2);
    fast(four, p, 3, 0.4);
    fast(ten, p, 5, 500);
  }
  fast(four, Policy::Exhaustive, 2, 10);
  fast(four, Policy::Exhaustive, 3, 450);
  for (Policy p : {Policy::Eq7, Policy::Eq8, Policy::Eq9})
    c.check(ten.find(p, 5)->cpuMsPerAction < 5, std::string("10 rooms, ") + toString(p) +
                                                    fmt(" depth 5: %.4f ms per action < 5, wall %.4f",
                                                        ten.find(p, 5)->cpuMsPerAction, ten.find(p, 5)->msPerAction));

  const double n = static_cast<double>(ten.actions);
  std::printf("\n10 rooms at depth 5: exhaustive search is infeasible there (%zu actions: ~%.1e sequences for the\n"
              "first action); compared instead with the deepest exhaustive row (depth %zu) and with depth 1:\n",
              ten.actions, n * (n - 1) * (n - 2) * (n - 3) * (n - 4), exhaustive10);
  const SimulationRow *q5 = ten.find(Policy::Eq8, 5), *q1 = ten.find(Policy::Eq8, 1);
  const SimulationRow* deepest = ten.find(Policy::Exhaustive, exhaustive10);
  if (deepest)
    std::printf("  eq8 depth 5 %.1f vs exhaustive depth %zu %.1f (%+.2f%%)\n", q5->mean, exhaustive10, deepest->mean,
                100 * (q5->mean / deepest->mean - 1));
  std::printf("  eq8 depth 5 vs depth 1: %+.1f%% (the reference: 12%% better)\n", 100 * (q5->mean / q1->mean - 1));
  std::printf("\n%d targets met, %d missed\n", c.met, c.missed);
  return 0;
}
