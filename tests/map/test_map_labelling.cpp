// The map's MAP labelling through TRW-S (forced by a clique limit the junction tree
// cannot meet) on small grid buildings: when TRW-S certifies its labelling, it is the
// junction tree's labelling (same log score on the category graph; other categories
// only where the optimum is tied); the bound holds either way.
#include <gtest/gtest.h>

#include <cmath>

#include "map/conceptual_map.h"
#include "sim/grid_building.h"
#include "tests/map/map_fixtures.h"

namespace loci {
namespace {

using namespace maptest;

TEST(ConceptualMapLabelling, TrwsEqualsTheJunctionTreeWhenCertified) {
  const KnowledgeBase kb = siteKb();
  const DefaultKnowledge& k = kb.knowledge();
  std::size_t certified = 0, runs = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    GridBuildingParams gp;
    gp.rooms = 8 + 3 * seed;
    gp.seed = seed;
    const GridBuilding g = GridBuilding::make(k, gp);
    ConceptualMapParams jp;
    jp.exactMapMaxCliqueEntries = 1e8;  // the junction tree up to 20 rooms (cliques of 11^7 entries)
    ConceptualMap exact(k, jp);
    exact.applyAll(g.updates);
    ConceptualMapParams tp;
    tp.exactMapMaxCliqueEntries = 1;  // refuses the junction tree: the TRW-S path
    ConceptualMap approx(k, tp);
    approx.applyAll(g.updates);
    const MapLabelling jt = exact.mapLabelling(), trws = approx.mapLabelling();
    ASSERT_EQ(jt.method, "jt");
    ASSERT_TRUE(jt.exact);
    ASSERT_EQ(trws.method, "trws");
    ++runs;
    // The bound holds whatever happens: the labelling never beats the optimum.
    EXPECT_LE(trws.logScore, jt.logScore + 1e-9) << "seed " << seed;
    EXPECT_GE(trws.gap, -1e-9) << "seed " << seed;
    if (!trws.exact) continue;
    ++certified;
    EXPECT_EQ(trws.stop, StopReason::Converged);
    EXPECT_NEAR(trws.logScore, jt.logScore, 1e-9 * std::max(1.0, std::abs(jt.logScore))) << "seed " << seed;
    // Scores equal: the categories differ only where the junction tree's labelling
    // has a tie (changing that area alone to TRW-S's category keeps its score).
    const FactorGraph& cg = exact.categoryGraph().graph();
    std::vector<std::size_t> x(cg.numVariables(), 0);
    for (const auto& [a, c] : jt.category) x[exact.categoryGraph().var(a)] = c;
    for (const auto& [a, c] : trws.category) {
      if (jt.category.at(a) == c) continue;
      std::vector<std::size_t> y = x;
      y[exact.categoryGraph().var(a)] = c;
      EXPECT_NEAR(cg.logScore(y), jt.logScore, 1e-9 * std::max(1.0, std::abs(jt.logScore)))
          << "seed " << seed << ", area " << a;
    }
  }
  // The grid buildings' category graphs are attractive enough for the certificate.
  EXPECT_GE(certified, runs - 1);
}

}  // namespace
}  // namespace loci
