// Loopy BP to convergence (tol 1e-9) on the shared Ising grids, for every schedule.
//
//   build/bench/bench_bp [--runs N] [--runs300 N] [--no-baseline] [--no-grid300]
//
// Prints one table row per grid and schedule: best wall time of `runs` runs of
// LoopyBP::run() (reading the file is timed apart), passes, stop reason, final largest
// message change, and the process's peak resident memory so far (getrusage). Ratios:
//  - against a baseline run in the same command: a plain BP written with the generic
//    Factor operations (products and marginals of Factor objects, sequential schedule,
//    same tolerance) on grid100;
//  - against libDAI's times listed in ../shared/benchmarks/README.md (from another run
//    on this machine class, so only indicative).
#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/graph/factor_graph.h"
#include "engine/base/stopwatch.h"
#include "engine/io/fg_format.h"
#include "engine/approx/loopy_bp.h"

namespace {

using namespace loci;

// CPU time of this thread: less disturbed than wall time when the machine is shared.
double cpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double peakMB() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return static_cast<double>(ru.ru_maxrss) / 1024.0;  // ru_maxrss is in KiB on Linux
}

// The reference BP: messages are Factor objects, every update uses Factor products and
// sumMarginal, as a straightforward implementation would. Sequential schedule over the
// factors' edges; returns (passes, seconds).
std::pair<std::size_t, double> baselineBP(const FactorGraph& g, double tol, std::size_t maxPasses) {
  const Stopwatch t0;
  const std::size_t nf = g.numFactors();
  std::vector<std::vector<Factor>> toVar(nf);  // toVar[a][k]: message a -> k-th variable of a
  for (std::size_t a = 0; a < nf; ++a)
    for (std::size_t k = 0; k < g.factor(a).arity(); ++k) {
      const VarId v = g.factor(a).vars()[k];
      const std::size_t c = g.variable(v).card();
      toVar[a].push_back(Factor::constant({v}, {c}, 1.0 / static_cast<double>(c)));
    }
  auto slot = [&](std::size_t b, VarId v) { return g.factor(b).position(v); };
  std::size_t passes = 0;
  while (passes < maxPasses) {
    double md = 0.0;
    for (std::size_t a = 0; a < nf; ++a) {
      const Factor& f = g.factor(a);
      for (std::size_t k = 0; k < f.arity(); ++k) {
        Factor prod = f;
        for (std::size_t j = 0; j < f.arity(); ++j) {
          if (j == k) continue;
          const VarId u = f.vars()[j];
          Factor cav = Factor::constant({u}, {g.variable(u).card()}, 1.0);
          for (std::size_t b : g.factorsOf(u))
            if (b != a) cav *= toVar[b][slot(b, u)];
          prod *= cav;
        }
        const Factor m = prod.sumMarginal({f.vars()[k]}).normalized();
        for (std::size_t s = 0; s < m.size(); ++s) md = std::max(md, std::abs(m[s] - toVar[a][k][s]));
        toVar[a][k] = m;
      }
    }
    ++passes;
    if (md <= tol) break;
  }
  return {passes, t0.seconds()};
}

struct Row {
  std::string grid, schedule;
  double secs, cpu, libdai;
  std::size_t passes;
  std::string stop;
  double maxDiff, mb;
};

}  // namespace

int main(int argc, char** argv) {
  int runs = 3, runs300 = 1;
  bool baseline = true, grid300 = true;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--runs") && i + 1 < argc) runs = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--runs300") && i + 1 < argc) runs300 = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--no-baseline")) baseline = false;
    else if (!std::strcmp(argv[i], "--no-grid300")) grid300 = false;
    else {
      std::printf("usage: %s [--runs N] [--runs300 N] [--no-baseline] [--no-grid300]\n", argv[0]);
      return std::strcmp(argv[i], "--help") ? 1 : 0;
    }
  }
  const std::string dir = std::string(LOCI_SHARED_DIR) + "/benchmarks/grids/";
  struct Grid {
    std::string name;
    int runs;
    double libdai[4];  // README: PARALL, SEQFIX, SEQRND, SEQMAX (lower end of ranges)
  };
  std::vector<Grid> grids{{"grid100_w05", runs, {1.49, 1.12, 3.26, 3.46}}};
  if (grid300) grids.push_back({"grid300_w05", runs300, {33.0, 15.6, 86.0, 60.0}});
  const BPSchedule schedules[] = {BPSchedule::Parallel, BPSchedule::Sequential, BPSchedule::Random,
                                  BPSchedule::Residual};

  std::vector<Row> rows;
  double seq100 = 0.0, best300 = -1.0, best300Cpu = 0.0;
  std::string best300Schedule;
  for (const Grid& gr : grids) {
    const std::string path = dir + gr.name + ".fg";
    if (!std::filesystem::exists(path)) {
      std::printf("%s is absent: skipped\n", path.c_str());
      continue;
    }
    const Stopwatch t0;
    const FactorGraph g = readFgFile(path);
    std::printf("%s: %zu variables, %zu factors, read in %.2f s\n", gr.name.c_str(), g.numVariables(),
                g.numFactors(), t0.seconds());
    for (int s = 0; s < 4; ++s) {
      LoopyBPParams p;
      p.schedule = schedules[s];
      p.tolerance = 1e-9;
      double best = 1e300, bestCpu = 1e300;
      InferenceResult r;
      for (int k = 0; k < gr.runs; ++k) {
        LoopyBP bp(g, p);  // construction (flattening) is not timed: it is done once per model
        const Stopwatch t1;
        const double c1 = cpuSeconds();
        r = bp.run();
        best = std::min(best, t1.seconds());
        bestCpu = std::min(bestCpu, cpuSeconds() - c1);
      }
      rows.push_back({gr.name, toString(p.schedule), best, bestCpu, gr.libdai[s], r.iterations, toString(r.stop),
                      r.maxDiff, peakMB()});
      if (gr.name == "grid100_w05" && p.schedule == BPSchedule::Sequential) seq100 = best;
      if (gr.name == "grid300_w05" && r.converged() && (best300 < 0 || best < best300)) {
        best300 = best;
        best300Cpu = bestCpu;
        best300Schedule = toString(p.schedule);
      }
    }
  }

  std::printf("\n%-12s %-11s %9s %9s %7s %-10s %10s %9s %12s\n", "grid", "schedule", "wall [s]", "cpu [s]",
              "passes", "stop", "max diff", "peak MB", "libDAI/loci");
  for (const Row& r : rows)
    std::printf("%-12s %-11s %9.4f %9.4f %7zu %-10s %10.2e %9.1f %11.1fx\n", r.grid.c_str(), r.schedule.c_str(),
                r.secs, r.cpu, r.passes, r.stop.c_str(), r.maxDiff, r.mb, r.libdai / r.secs);
  std::printf("(libDAI times are from ../shared/benchmarks/README.md, another run on this machine class; the\n"
              " lower end of its ranges is used. Peak MB is the process's peak so far.)\n");

  if (baseline && seq100 > 0.0) {
    const FactorGraph g = readFgFile(dir + "grid100_w05.fg");
    const double c0 = cpuSeconds();
    const auto [passes, secs] = baselineBP(g, 1e-9, 10000);
    const double cpu = cpuSeconds() - c0;
    std::printf("\nbaseline (generic Factor ops, sequential) on grid100_w05: %.3f s wall, %.3f s cpu, %zu passes; "
                "loci sequential is %.1fx faster (wall)\n",
                secs, cpu, passes, secs / seq100);
  }
  if (best300 >= 0.0)
    std::printf("\ngrid300_w05 target (< 1 s to convergence, single thread): %s, best %.3f s wall, %.3f s cpu (%s "
                "schedule)\n",
                best300 < 1.0 ? "MET" : "NOT met", best300, best300Cpu, best300Schedule.c_str());
  return 0;
}
