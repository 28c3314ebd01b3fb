// Scene reasoning with class-pair priors (eq. (15), models/spatial_classes.loci): the
// exact solvers against brute force over the ground model on small random scenes with
// classes, the priors moving the answer the way the knowledge says (a book near a
// bookcase, a cup near a cupboard; the cup's prior from a layered site file, with its
// provenance), `loci scene --kb` saying which model it used, and `loci query
// models/spatial_classes.loci --kb` layering the same priors as parameters.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include <nlohmann/json.hpp>

#include "engine/exact/brute_force.h"
#include "kb/default/knowledge_base.h"
#include "perception/perception_json.h"
#include "scene/scene_reasoner.h"
#include "scene/spatial_axiom_model.h"
#include "sim/random_scenes.h"
#include "tests/support/run_command.h"
#include "tests/support/temp_dir.h"

namespace loci {
namespace {

const std::vector<std::string> kClasses{"book", "box", "table"};

RelationPriors randomPriors(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.05, 0.95);
  RelationPriors::Table on, in;
  for (const auto& a : kClasses)
    for (const auto& b : kClasses) {
      if (u(rng) < 0.6) on[{a, b}] = u(rng);  // some pairs unlisted: no information
      if (u(rng) < 0.6) in[{a, b}] = u(rng);
    }
  return RelationPriors(on, in, 0.0, 0.0);
}

double relationMarginal(const InferenceResult& bf, const SceneGrounding& g, const SceneRelation& r) {
  for (const GroundedRelation& gr : g.relations())
    if (gr.relation == r.relation && gr.trajector == r.trajector && gr.landmark == r.landmark)
      return bf.marginals[gr.var][1];
  ADD_FAILURE() << "relation not grounded";
  return -1.0;
}

TEST(SceneClasses, ExactSolversEqualBruteForceOnTheGroundModel) {
  std::mt19937_64 rng(515);
  int compared = 0, withPriors = 0;
  for (int trial = 0; trial < 8; ++trial) {
    Scene s = testing::randomScene(3 + trial % 2, 1 + trial % 2, 0.6, rng);
    std::uniform_int_distribution<std::size_t> pick(0, kClasses.size());  // kClasses.size(): no class
    for (SceneObject& o : s.objects) {
      const std::size_t c = pick(rng);
      if (c < kClasses.size()) o.objectClass = kClasses[c];
    }
    const RelationPriors priors = randomPriors(rng);
    const dsl::ParameterSet params = classPriorParameters(priors);
    const SceneGrounding grounding(s, perceiveRelations(s), spatialClassModel(), SceneGrounding::defaultParams(),
                                   &params);
    if (grounding.graph().numVariables() > 22) continue;  // brute force only when tiny
    ++compared;
    withPriors += grounding.hasPriors() ? 1 : 0;
    const InferenceResult bf = BruteForce().run(grounding.graph());
    for (const SceneExactSolver solver : {SceneExactSolver::WorldForests, SceneExactSolver::GroundModel}) {
      SceneReasonerParams p;
      p.method = SceneMethod::Exact;
      p.exactSolver = solver;
      const SceneReasoning r = SceneReasoner(p, priors).run(s);
      const std::string what = "trial " + std::to_string(trial) + " " + r.solver;
      ASSERT_EQ(r.method, "exact") << what;
      EXPECT_EQ(r.model, "spatial_classes") << what;
      EXPECT_EQ(r.classPriorsUsed, grounding.hasPriors()) << what;
      for (const SceneRelation& rel : r.relations)
        EXPECT_NEAR(rel.marginal, relationMarginal(bf, grounding, rel), 1e-9) << what;
      ASSERT_TRUE(r.logZ && bf.logZ);
      EXPECT_NEAR(*r.logZ, *bf.logZ, 1e-9) << what;
      ASSERT_TRUE(r.mapLogScore.has_value());
      EXPECT_NEAR(*r.mapLogScore, grounding.graph().logScore(bf.map->assignment), 1e-9) << what;
    }
  }
  EXPECT_GE(compared, 4);
  EXPECT_GE(withPriors, 3);  // the priors acted in most of the compared scenes
}

TEST(SceneClasses, WithoutClassesOrKnowledgeTheAxiomsAlone) {
  Scene s = loadPerceptionFile(std::string(LOCI_SOURCE_DIR) + "/examples/scenes/book_and_cup.json");
  const SceneReasoning plain = SceneReasoner().run(s);
  EXPECT_EQ(plain.model, "spatial_axioms");
  for (SceneObject& o : s.objects) o.objectClass.clear();
  const SceneReasoning unclassed =
      SceneReasoner({}, KnowledgeBase::load({KnowledgeBase::defaultFile()}).knowledge().relations()).run(s);
  EXPECT_EQ(unclassed.model, "spatial_axioms");
  EXPECT_FALSE(unclassed.classPriorsUsed);
}

double marginalOf(const SceneReasoning& r, SpatialRelation rel, const std::string& x, const std::string& y) {
  for (const SceneRelation& e : r.relations)
    if (e.relation == rel && r.objectIds[e.trajector] == x && r.objectIds[e.landmark] == y) return e.marginal;
  ADD_FAILURE() << "no relation " << x << " " << y;
  return -1.0;
}

TEST(SceneClasses, PriorsMoveTheAnswerTheWayTheKnowledgeSays) {
  // Perception leans the wrong way: the book rather on the cupboard, the cup rather in
  // the bookcase (0.51 against 0.49). The default knowledge has P(book ON bookcase) =
  // 0.545; the site file adds P(cup IN cupboard) = 0.8.
  const std::string dir = std::string(LOCI_SOURCE_DIR) + "/examples/scenes/";
  const Scene s = loadPerceptionFile(dir + "book_and_cup.json");
  const KnowledgeBase kb = KnowledgeBase::load({KnowledgeBase::defaultFile(), dir + "kitchen-site.yaml"});
  const ValueOrigin cup = kb.provenance("relations/cup/in/cupboard");
  EXPECT_NE(cup.file.find("kitchen-site.yaml"), std::string::npos);
  EXPECT_FALSE(cup.viaDefault);
  EXPECT_NE(kb.provenance("relations/book/on/bookcase").file.find("conceptual-map.yaml"), std::string::npos);

  const SceneReasoning plain = SceneReasoner().run(s);
  const SceneReasoning known = SceneReasoner({}, kb.knowledge().relations()).run(s);
  EXPECT_EQ(known.model, "spatial_classes");
  EXPECT_TRUE(known.classPriorsUsed);
  const auto on = SpatialRelation::On, in = SpatialRelation::In;
  // Without the knowledge, perception decides.
  EXPECT_LT(marginalOf(plain, on, "book", "bookcase"), marginalOf(plain, on, "book", "cupboard"));
  EXPECT_GT(marginalOf(plain, in, "cup", "bookcase"), marginalOf(plain, in, "cup", "cupboard"));
  // With it, each moves toward its class's landmark, far enough to change the order.
  EXPECT_GT(marginalOf(known, on, "book", "bookcase"), marginalOf(plain, on, "book", "bookcase"));
  EXPECT_GT(marginalOf(known, in, "cup", "cupboard"), marginalOf(plain, in, "cup", "cupboard"));
  EXPECT_GT(marginalOf(known, on, "book", "bookcase"), marginalOf(known, on, "book", "cupboard"));
  EXPECT_GT(marginalOf(known, in, "cup", "cupboard"), marginalOf(known, in, "cup", "bookcase"));
  // And the MAP follows.
  const auto objects = [&](const std::string& id) {
    for (std::size_t i = 0; i < s.objects.size(); ++i)
      if (s.objects[i].id == id) return i;
    return s.objects.size();
  };
  EXPECT_TRUE(plain.mapWorld.get(on, objects("book"), objects("cupboard")));
  EXPECT_TRUE(known.mapWorld.get(on, objects("book"), objects("bookcase")));
  EXPECT_TRUE(known.mapWorld.get(in, objects("cup"), objects("cupboard")));
}

TEST(SceneClasses, CliSaysWhichModelItUsed) {
  const std::string dir = std::string(LOCI_SOURCE_DIR) + "/examples/scenes/";
  const std::string kb = " --kb " + std::string(LOCI_SOURCE_DIR) + "/kb/default/conceptual-map.yaml --kb " + dir +
                         "kitchen-site.yaml";
  const testing::CliRun json = testing::runCli("scene " + dir + "book_and_cup.json --json" + kb);
  ASSERT_EQ(json.status, 0) << json.out;
  const auto j = nlohmann::json::parse(json.out);
  EXPECT_EQ(j["model"], "spatial_classes");
  EXPECT_EQ(j["class_priors"], true);
  bool sawPrior = false;
  for (const auto& r : j["relations"])
    if (r["args"][0] == "cup" && r["args"][1] == "cupboard" && r["relation"] == "In")
      sawPrior = std::abs(r["prior"].get<double>() - 0.8) < 1e-12;
  EXPECT_TRUE(sawPrior);
  const testing::CliRun text = testing::runCli("scene " + dir + "book_and_cup.json" + kb);
  ASSERT_EQ(text.status, 0) << text.out;
  EXPECT_NE(text.out.find("model: spatial_classes (class-pair priors"), std::string::npos) << text.out;
  const testing::CliRun none = testing::runCli("scene " + dir + "book_and_cup.json --json");
  ASSERT_EQ(none.status, 0) << none.out;
  EXPECT_EQ(nlohmann::json::parse(none.out)["model"], "spatial_axioms");
}

// The scene as the instances of models/spatial_classes.loci (docs/instances-json.md):
// objects, base objects, class instances "class:C" with class_of, the perceived values.
nlohmann::json sceneInstances(const Scene& s) {
  nlohmann::json j;
  j["instances"]["Object"] = nlohmann::json::array();
  j["instances"]["ObjectClass"] = nlohmann::json::array();
  j["relations"]["base"] = nlohmann::json::array();
  j["relations"]["class_of"] = nlohmann::json::array();
  for (const SceneObject& o : s.objects) {
    j["instances"]["Object"].push_back(o.id);
    if (o.base) j["relations"]["base"].push_back(o.id);
    if (o.objectClass.empty()) continue;
    const std::string c = SceneGrounding::classInstance(o.objectClass);
    if (std::find(j["instances"]["ObjectClass"].begin(), j["instances"]["ObjectClass"].end(), c) ==
        j["instances"]["ObjectClass"].end())
      j["instances"]["ObjectClass"].push_back(c);
    j["relations"]["class_of"].push_back({o.id, c});
  }
  j["evidence"]["perceived_On"] = nlohmann::json::array();
  j["evidence"]["perceived_In"] = nlohmann::json::array();
  for (const PerceivedRelation& r : perceiveRelations(s))
    if (r.p)
      j["evidence"][r.relation == SpatialRelation::On ? "perceived_On" : "perceived_In"].push_back(
          {{"args", {s.objects[r.trajector].id, s.objects[r.landmark].id}}, {"p", *r.p}});
  return j;
}

TEST(SceneClasses, QueryWithKnowledgeLayersTheClassPriorsAsLociSceneDoes) {
  const std::string dir = std::string(LOCI_SOURCE_DIR) + "/examples/scenes/";
  const std::string scene = dir + "book_and_cup.json";
  const testing::TempDir tmp("loci-query-classes");
  const std::string instances = tmp.write("instances.json", sceneInstances(loadPerceptionFile(scene)).dump());
  const std::string kb = " --kb " + std::string(LOCI_SOURCE_DIR) + "/kb/default/conceptual-map.yaml --kb " + dir +
                         "kitchen-site.yaml";
  const std::string model = std::string(LOCI_SOURCE_DIR) + "/models/spatial_classes.loci";
  const testing::CliRun reasoned = testing::runCli("scene " + scene + " --json --method exact" + kb);
  ASSERT_EQ(reasoned.status, 0) << reasoned.out;
  const testing::CliRun queried = testing::runCli("query " + model + " --instances " + instances + " --json" + kb);
  ASSERT_EQ(queried.status, 0) << queried.out;
  const testing::CliRun bare = testing::runCli("query " + model + " --instances " + instances + " --json");
  ASSERT_EQ(bare.status, 0) << bare.out;
  const auto r = nlohmann::json::parse(reasoned.out), q = nlohmann::json::parse(queried.out)["marginals"],
             b = nlohmann::json::parse(bare.out)["marginals"];
  ASSERT_TRUE(r["class_priors"].get<bool>());
  std::size_t compared = 0, moved = 0;
  for (const auto& rel : r["relations"]) {
    if (rel["relation"] == "On_t") continue;
    const std::string name = rel["relation"].get<std::string>() + "(" + rel["args"][0].get<std::string>() + "," +
                             rel["args"][1].get<std::string>() + ")";
    ASSERT_TRUE(q.contains(name)) << name;
    EXPECT_NEAR(q[name][1].get<double>(), rel["marginal"].get<double>(), 1e-9) << name;
    ++compared;
    if (std::abs(b[name][1].get<double>() - rel["marginal"].get<double>()) > 1e-3) ++moved;
  }
  EXPECT_GE(compared, 8u);
  EXPECT_GE(moved, 2u);  // without the knowledge the priors are absent, and the answer differs
}

}  // namespace
}  // namespace loci
