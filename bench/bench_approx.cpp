// TRW-BP and Gibbs sampling against sequential loopy BP (the baseline, run in the same
// command), and the junction tree's thread scaling:
//
//   build/bench/bench_approx [--max-passes N] [--samples N] [--burn-in N] [--rows R]
//
// 1. grid100_w10.fg (sequential BP does not converge): each method's time and why it
//    stopped; exact inference is infeasible there, so the methods are compared with each
//    other (largest marginal difference) and Gibbs reports its standard errors.
// 2. Where exact is feasible, grid16_w05.fg and the first --rows (12) rows of
//    grid100_w10 (1,200 variables, the same couplings): each method's time and largest
//    marginal error and log Z error against the junction tree; TRW's log Z is a bound.
// 3. Junction-tree threads: best of three runs at 1 and 2 threads, ratio of times, on
//    the row crop (a chain of cliques: no independent subtrees to run) and on 64
//    disjoint random 8x8 grids (a forest: the bushy case); the same marginals checked.
// BP and TRW run at most --max-passes passes (2000) to tolerance 1e-9; Gibbs runs 4
// chains of --samples (20000) samples after --burn-in (1000) sweeps, one run each.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "engine/approx/gibbs_marginals.h"
#include "engine/approx/loopy_bp.h"
#include "engine/approx/trw_bp.h"
#include "engine/base/seeded_random.h"
#include "engine/base/stopwatch.h"
#include "engine/exact/junction_tree.h"
#include "engine/io/fg_format.h"

namespace {

using namespace loci;

struct Row {
  std::string what;
  InferenceResult r;
  double secs = 0.0;
  double meanSe = -1.0;  // Gibbs only
};

std::vector<Row> runAll(const FactorGraph& g, std::size_t maxPasses, std::size_t samples, std::size_t burnIn) {
  std::vector<Row> rows;
  LoopyBPParams bp;
  bp.maxIterations = maxPasses;
  Stopwatch c0;
  rows.push_back({"bp sequential", LoopyBP(g, bp).run(), 0.0});
  rows.back().secs = c0.seconds();
  for (double d : {0.0, 0.5}) {
    TreeReweightedBPParams tp;
    tp.maxIterations = maxPasses;
    tp.damping = d;
    Stopwatch c;
    rows.push_back({d > 0 ? "trw damping 0.5" : "trw", TreeReweightedBP(g, {}, tp).run(), 0.0});
    rows.back().secs = c.seconds();
  }
  GibbsMarginalsParams gp;
  gp.samples = samples;
  gp.burnIn = burnIn;
  Stopwatch c1;
  const GibbsMarginalsResult mc = GibbsMarginals(gp).run(g);
  double se = 0.0;
  std::size_t n = 0;
  for (const auto& v : mc.stdError)
    for (double x : v) se += x, ++n;
  rows.push_back({"gibbs 4 chains", mc.inference, c1.seconds(), se / double(std::max<std::size_t>(n, 1))});
  return rows;
}

void print(const std::string& grid, const std::vector<Row>& rows, const InferenceResult* exact) {
  std::printf("\n%s%s\n", grid.c_str(), exact ? "  (errors against the junction tree)" : "  (no exact answer)");
  std::printf("  %-16s %9s %8s %-16s %10s %12s %12s %10s\n", "method", "time s", "vs bp", "stop", "passes",
              exact ? "max |err|" : "max|d| trw", exact ? "logZ - exact" : "log Z", "mean se");
  const Row& base = rows.front();
  const Row* trw = &rows[1];
  for (const Row& row : rows) {
    const double d = exact ? maxMarginalDiff(row.r.marginals, exact->marginals)
                           : maxMarginalDiff(row.r.marginals, trw->r.marginals);
    const double lz = row.r.logZ ? (exact ? *row.r.logZ - *exact->logZ : *row.r.logZ) : 0.0;
    std::printf("  %-16s %9.3f %8.2f %-16s %10zu %12.3e %12s %10s\n", row.what.c_str(), row.secs,
                row.secs / base.secs, toString(row.r.stop).c_str(), row.r.iterations, d,
                row.r.logZ ? std::to_string(lz).c_str() : "-",
                row.meanSe >= 0 ? std::to_string(row.meanSe).c_str() : "-");
  }
}

// The first rows * 100 variables of a 100-wide row-major grid and the factors among them.
FactorGraph crop(const FactorGraph& g, std::size_t keep) {
  FactorGraph out;
  std::map<VarId, VarId> id;
  for (VarId v = 0; v < g.numVariables(); ++v)
    if (std::stoul(g.variable(v).name()) < keep) id[v] = out.addVariable(g.variable(v));
  for (const Factor& f : g.factors()) {
    if (!std::all_of(f.vars().begin(), f.vars().end(), [&](VarId v) { return id.count(v) > 0; })) continue;
    std::vector<VarId> vars;
    for (VarId v : f.vars()) vars.push_back(id[v]);
    out.addFactor(Factor(vars, f.cards(), f.values()));
  }
  return out;
}

// `count` disjoint rows x rows Ising grids with random couplings (a bushy junction tree).
FactorGraph forestOfGrids(std::size_t count, std::size_t side) {
  FactorGraph g;
  SeededRandom rng(7);
  for (std::size_t k = 0; k < count; ++k) {
    const VarId base = static_cast<VarId>(g.numVariables());
    for (std::size_t i = 0; i < side * side; ++i) g.addVariable(Variable("x" + std::to_string(base + i), 2));
    auto ising = [&](VarId a, VarId b) {
      const double w = std::exp(rng.uniform(-1.0, 1.0));
      g.addFactor(Factor({a, b}, {2, 2}, {w, 1.0 / w, 1.0 / w, w}));
    };
    for (std::size_t r = 0; r < side; ++r)
      for (std::size_t c = 0; c < side; ++c) {
        const VarId v = static_cast<VarId>(base + r * side + c);
        g.addFactor(Factor({v}, {2}, {std::exp(rng.uniform(-0.5, 0.5)), 1.0}));
        if (c + 1 < side) ising(v, v + 1);
        if (r + 1 < side) ising(v, static_cast<VarId>(v + side));
      }
  }
  return g;
}

void threadScaling(const std::string& name, const FactorGraph& g) {
  double best[2] = {1e300, 1e300};
  InferenceResult r[2];
  for (int t = 0; t < 2; ++t) {
    JunctionTreeParams p;
    p.threads = std::size_t(t + 1);
    p.factorMarginals = false;
    for (int k = 0; k < 3; ++k) {
      Stopwatch c;
      r[t] = JunctionTree(p).run(g);
      best[t] = std::min(best[t], c.seconds());
    }
  }
  std::printf("  %-28s %9.3f s at 1 thread, %9.3f s at 2: speed-up %.2fx, marginals differ by %.1e\n",
              name.c_str(), best[0], best[1], best[0] / best[1], maxMarginalDiff(r[0].marginals, r[1].marginals));
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t maxPasses = 2000, samples = 20000, burnIn = 1000, rows = 12;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--max-passes") && i + 1 < argc) maxPasses = std::strtoul(argv[++i], nullptr, 10);
    else if (!std::strcmp(argv[i], "--samples") && i + 1 < argc) samples = std::strtoul(argv[++i], nullptr, 10);
    else if (!std::strcmp(argv[i], "--burn-in") && i + 1 < argc) burnIn = std::strtoul(argv[++i], nullptr, 10);
    else if (!std::strcmp(argv[i], "--rows") && i + 1 < argc) rows = std::strtoul(argv[++i], nullptr, 10);
    else {
      std::printf("usage: %s [--max-passes N] [--samples N] [--burn-in N] [--rows R]\n", argv[0]);
      return std::strcmp(argv[i], "--help") ? 1 : 0;
    }
  }
  const std::string dir = std::string(LOCI_SHARED_DIR) + "/benchmarks/grids/";
  if (!std::filesystem::exists(dir + "grid100_w10.fg")) {
    std::printf("skipped: %s holds no grid100_w10.fg\n", dir.c_str());
    return 0;
  }
  const FactorGraph w10 = readFgFile(dir + "grid100_w10.fg");
  print("grid100_w10 (10,000 variables)", runAll(w10, maxPasses, samples, burnIn), nullptr);
  const FactorGraph cropped = crop(w10, rows * 100);
  std::vector<std::pair<std::string, FactorGraph>> small;
  if (std::filesystem::exists(dir + "grid16_w05.fg")) small.emplace_back("grid16_w05", readFgFile(dir + "grid16_w05.fg"));
  small.emplace_back("grid100_w10, first " + std::to_string(rows) + " rows", cropped);
  for (const auto& [name, g] : small) {
    const InferenceResult exact = JunctionTree().run(g);
    print(name + " (" + std::to_string(g.numVariables()) + " variables)", runAll(g, maxPasses, samples, burnIn), &exact);
  }
  std::printf("\njunction tree, threads\n");
  threadScaling("grid100_w10 rows crop", cropped);
  threadScaling("64 disjoint 8x8 grids", forestOfGrids(64, 8));
  return 0;
}
