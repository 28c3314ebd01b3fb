// How tight TRW's log Z bound is once factors of arity 3 and 4 go through the
// hidden-variable encoding, against loopy BP's Bethe estimate (the baseline, run in
// the same command) on the same models:
//
//   build/bench/bench_trw_arity [--models N]
//
// For each largest arity 2, 3 and 4: --models (200) seeded random models of 6 variables
// and 7 factors (tests/support/random_models.h, dense(6, 7, arity); odd seeds with 20%
// hard zeros), exact log Z by brute force. Per method: how many runs converged, the
// mean and largest log Z - exact log Z over the converged runs (TRW: >= 0 is the bound;
// any violation is counted) and the largest marginal error; then TRW's mean gap over
// BP's mean |error|.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "engine/approx/loopy_bp.h"
#include "engine/approx/trw_bp.h"
#include "engine/base/error.h"
#include "engine/exact/brute_force.h"
#include "tests/support/random_models.h"

namespace {

struct Tally {
  int converged = 0, violations = 0;
  double sumGap = 0.0, maxGap = 0.0, maxErr = 0.0;
  void add(const loci::InferenceResult& r, const loci::InferenceResult& exact, bool bound) {
    if (!r.converged()) return;
    ++converged;
    const double gap = *r.logZ - *exact.logZ;
    if (bound && gap < -1e-9) ++violations;
    sumGap += bound ? gap : std::abs(gap);
    maxGap = std::max(maxGap, std::abs(gap));
    maxErr = std::max(maxErr, loci::maxMarginalDiff(r.marginals, exact.marginals));
  }
  double mean() const { return converged ? sumGap / converged : 0.0; }
};

}  // namespace

int main(int argc, char** argv) {
  using namespace loci;
  int models = 200;
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], "--models") == 0) models = std::atoi(argv[i + 1]);
  std::printf("%-7s %-4s %7s %9s %10s %9s %10s\n", "arity", "", "models", "converged", "mean gap", "max |gap|",
              "max |err|");
  for (std::size_t arity : {2, 3, 4}) {
    Tally trw, bp;
    int feasible = 0;
    for (int seed = 1; seed <= models; ++seed) {
      testing::RandomModelOptions o;
      o.zeroProbability = seed % 2 == 0 ? 0.0 : 0.2;
      testing::RandomModels rm(static_cast<std::uint64_t>(seed), o);
      const FactorGraph g = rm.dense(6, 7, arity);
      InferenceResult exact;
      try {
        exact = BruteForce().run(g);
      } catch (const InconsistentEvidence&) {
        continue;
      }
      ++feasible;
      TreeReweightedBPParams tp;
      tp.tolerance = 1e-13;
      tp.damping = 0.3;
      trw.add(TreeReweightedBP(g, {}, tp).run(), exact, true);
      LoopyBPParams bpp;
      bpp.tolerance = 1e-13;
      bpp.damping = 0.3;
      bpp.logDomain = true;
      bp.add(LoopyBP(g, bpp).run(), exact, false);
    }
    for (const auto& [name, t] : {std::pair{"bp", &bp}, std::pair{"trw", &trw}})
      std::printf("%-7zu %-4s %7d %9d %10.4f %9.4f %10.4f\n", arity, name, feasible, t->converged, t->mean(), t->maxGap,
                  t->maxErr);
    std::printf("%-7zu trw bound violations %d; TRW mean gap / BP mean |error| = %.1f\n", arity, trw.violations,
                bp.mean() > 0 ? trw.mean() / bp.mean() : 0.0);
  }
}
