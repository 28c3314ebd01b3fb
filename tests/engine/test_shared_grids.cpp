// Against the shared benchmarks (skipped when absent): libDAI's exact marginals of the
// robot's conceptual graph and libDAI's BP fixed point on a 100x100 Ising grid.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "engine/io/fg_format.h"
#include "engine/io/reference_marginals.h"
#include "engine/exact/junction_tree.h"
#include "engine/approx/loopy_bp.h"

namespace loci {
namespace {

std::string shared(const std::string& rel) { return std::string(LOCI_SHARED_DIR) + "/benchmarks/" + rel; }

#define REQUIRE_FILES(...)                                                         \
  for (const std::string& f : {__VA_ARGS__})                                       \
    if (!std::filesystem::exists(f)) GTEST_SKIP() << f << " is absent";

// Largest difference to the reference over every variable (each must be listed).
double worstDiff(const FactorGraph& g, const InferenceResult& r, const ReferenceMarginals& ref) {
  EXPECT_EQ(ref.labels.size(), g.numVariables());
  double d = 0.0;
  for (VarId v = 0; v < g.numVariables(); ++v) {
    const auto* m = ref.find(g.variable(v).name());
    if (!m || m->size() != r.marginals[v].size()) {
      ADD_FAILURE() << "variable " << g.variable(v).name() << " missing or of another size in the reference";
      continue;
    }
    for (std::size_t s = 0; s < m->size(); ++s) d = std::max(d, std::abs((*m)[s] - r.marginals[v][s]));
  }
  return d;
}

TEST(SharedGrids, ConceptualSampleMatchesLibdaiJunctionTree) {
  const std::string fg = shared("robot/conceptual-sample1.fg"),
                    ref = shared("robot/conceptual-sample1.libdai-jtree.marginals");
  REQUIRE_FILES(fg, ref);
  const FactorGraph g = readFgFile(fg);
  const ReferenceMarginals jt = readReferenceMarginalsFile(ref);
  for (BPSchedule s : {BPSchedule::Parallel, BPSchedule::Sequential, BPSchedule::Random, BPSchedule::Residual})
    for (bool log : {false, true}) {
      LoopyBPParams p;
      p.schedule = s;
      p.logDomain = log;
      const InferenceResult r = LoopyBP(g, p).run();
      ASSERT_EQ(r.stop, StopReason::Converged);
      EXPECT_LE(worstDiff(g, r, jt), 1e-9) << toString(s);
      // The file gives log Z to 10 significant digits.
      EXPECT_NEAR(*r.logZ, jt.logZ, 1e-8) << toString(s);
    }
  // The graph survives a .fg round trip unchanged.
  std::ostringstream out;
  writeFg(out, g);
  std::istringstream in(out.str());
  EXPECT_TRUE(readFg(in, "round trip").equals(g, 0.0));
}

TEST(SharedGrids, ConceptualSampleJunctionTreeMatchesLibdai) {
  const std::string fg = shared("robot/conceptual-sample1.fg"),
                    ref = shared("robot/conceptual-sample1.libdai-jtree.marginals");
  REQUIRE_FILES(fg, ref);
  const FactorGraph g = readFgFile(fg);
  const ReferenceMarginals jt = readReferenceMarginalsFile(ref);
  const InferenceResult r = JunctionTree().run(g);
  EXPECT_LE(worstDiff(g, r, jt), 1e-9);
  EXPECT_NEAR(*r.logZ, jt.logZ, 1e-8);
}

TEST(SharedGrids, Grid100MatchesLibdaiBPFixedPoint) {
  const std::string fg = shared("grids/grid100_w05.fg"), ref = shared("grids/grid100_w05.libdai-bp.marginals");
  REQUIRE_FILES(fg, ref);
  const FactorGraph g = readFgFile(fg);
  ASSERT_EQ(g.numVariables(), 10000u);
  ASSERT_EQ(g.numFactors(), 29800u);
  const ReferenceMarginals bp = readReferenceMarginalsFile(ref);
  LoopyBPParams p;  // sequential, tol 1e-9: the fastest schedule here (bench/bench_bp)
  const InferenceResult r = LoopyBP(g, p).run();
  ASSERT_EQ(r.stop, StopReason::Converged);
  EXPECT_LE(worstDiff(g, r, bp), 1e-6);
  // libDAI prints log Z with 10 significant digits (about 1e-6 absolute here).
  EXPECT_NEAR(*r.logZ, bp.logZ, 1e-5);
}

}  // namespace
}  // namespace loci
