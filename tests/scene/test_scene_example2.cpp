// The reference's Example 2 configuration, "A on B in C" with the box C a base object
// (examples/scenes/a_on_b_in_c.json; the reference's Table I values are held back from
// our copy, so the perceived values are chosen for the configuration: A clearly on B,
// B clearly in C, and A's own In(A, C) perceived low, as when A rises above C's rim,
// although generous containment (8) puts A in C once it is on B in C). loci's MAP is the exact one (brute force over the
// ground model, computed here), while loopy max-product BP, which the reference's
// original implementation decoded, returns another world (docs/scene-reasoning.md,
// "Example 2").
#include <gtest/gtest.h>

#include <iostream>

#include <string>
#include <vector>

#include "engine/approx/loopy_bp.h"
#include "engine/exact/brute_force.h"
#include "perception/perception_json.h"
#include "scene/scene_description.h"
#include "scene/scene_reasoner.h"
#include "scene/spatial_axiom_model.h"

namespace loci {
namespace {

TEST(SceneExample2, LociReturnsTheExactMapAndMaxProductBPDecodesAnother) {
  const Scene s = loadPerceptionFile(std::string(LOCI_SOURCE_DIR) + "/examples/scenes/a_on_b_in_c.json");
  const SceneGrounding grounding(s, perceiveRelations(s), spatialAxiomModel());
  const FactorGraph& g = grounding.graph();
  const std::vector<std::string> ids{"A", "B", "C"};

  // The exact MAP by enumerating every assignment of the ground model.
  const InferenceResult bf = BruteForce().run(g);
  ASSERT_TRUE(bf.map.has_value());
  const RelationValues exact = grounding.truth(bf.map->assignment);
  const double exactScore = g.logScore(bf.map->assignment);
  EXPECT_EQ(describeSceneText(ids, exact), (std::vector<std::string>{"A on B", "B in C"}));

  // loci (auto and forced exact) returns it.
  for (SceneMethod m : {SceneMethod::Auto, SceneMethod::Exact}) {
    SceneReasonerParams p;
    p.method = m;
    const SceneReasoning r = SceneReasoner(p).run(s);
    EXPECT_EQ(r.method, "exact");
    EXPECT_TRUE(r.mapWorld.equals(exact)) << toString(m);
    ASSERT_TRUE(r.mapLogScore.has_value());
    EXPECT_NEAR(*r.mapLogScore, exactScore, 1e-12);
  }

  // Loopy max-product BP on the same graph, decoded from its max-marginals, converges
  // and returns a world that satisfies the axioms but is not the MAP.
  const InferenceResult mp = LoopyBP(g, SceneReasonerParams::defaultBP(BPSemiring::MaxProduct)).run();
  ASSERT_TRUE(mp.map.has_value());
  EXPECT_TRUE(mp.converged());
  const RelationValues decoded = grounding.truth(mp.map->assignment);
  const double decodedScore = g.logScore(mp.map->assignment);
  EXPECT_FALSE(decoded.equals(exact));
  EXPECT_NE(describeSceneText(ids, decoded), describeSceneText(ids, exact));
  EXPECT_GT(decodedScore, -1e300);            // feasible
  EXPECT_LT(decodedScore, exactScore - 0.1);  // and clearly worse
  std::cout << "exact MAP:";
  for (const auto& d : describeSceneText(ids, exact)) std::cout << " [" << d << "]";
  std::cout << " (log score " << exactScore << "); max-product BP decodes:";
  for (const auto& d : describeSceneText(ids, decoded)) std::cout << " [" << d << "]";
  std::cout << " (log score " << decodedScore << ")\n";
}

}  // namespace
}  // namespace loci
