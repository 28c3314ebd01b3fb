// The conceptual map's beliefs: the directly built graph equals the grounded shipped
// models, beliefs move the right way on constructed cases (checked against independent
// computations), and the planner queries agree with the knowledge.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/exact/junction_tree.h"
#include "map/conceptual_map.h"
#include "map/conceptual_map_graph.h"
#include "map/conceptual_map_grounding.h"
#include "tests/map/map_fixtures.h"

namespace loci {
namespace {

using namespace maptest;

// Three areas in a row: {1,2} -door 3- {4,5} -door 6- {7}, with some evidence.
std::vector<InstanceUpdate> threeAreas() {
  return {place(1, 0, 0), placeFrom(2, 1), placeFrom(3, 2, true), placeFrom(4, 3), placeFrom(5, 4),
          placeFrom(6, 5, true), placeFrom(7, 6),
          label(1, "appearance", "office", 0.8), label(4, "shape", "elongated", 0.7),
          label(5, "appearance", "hallway", 0.6), count(2, "computer", 1), count(7, "book", 0)};
}

TEST(ConceptualMapGraph, EqualsTheGroundedShippedModels) {
  const KnowledgeBase kb = siteKb();
  const DefaultKnowledge& k = kb.knowledge();
  MapState m(&k);
  m.applyAll(threeAreas());
  ASSERT_EQ(m.segmentation().areas().size(), 3u);
  const ConceptualMapGraph direct = ConceptualMapGraph::build(k, m);
  const dsl::GroundModel grounded = ConceptualMapGrounding::ground(k, m);
  EXPECT_EQ(grounded.graph.numVariables(), direct.graph().numVariables());
  EXPECT_EQ(grounded.graph.numFactors(), direct.graph().numFactors());
  const InferenceResult a = JunctionTree().run(direct.graph());
  const InferenceResult b = JunctionTree().run(grounded.graph);
  ASSERT_TRUE(a.logZ && b.logZ);
  EXPECT_NEAR(*a.logZ, *b.logZ, 1e-9);
  for (VarId v = 0; v < direct.graph().numVariables(); ++v) {
    const std::string& name = direct.graph().variable(v).name();
    const auto w = grounded.graph.find(name);
    ASSERT_TRUE(w) << name << " is not in the grounded model";
    EXPECT_EQ(grounded.graph.variable(*w).states(), direct.graph().variable(v).states()) << name;
    for (std::size_t s = 0; s < a.marginals[v].size(); ++s) EXPECT_NEAR(a.marginals[v][s], b.marginals[*w][s], 1e-9) << name;
  }
}

TEST(ConceptualMapGrounding, ParametersComeFromTheKnowledgeBase) {
  const KnowledgeBase kb = siteKb();
  const DefaultKnowledge& k = kb.knowledge();
  const dsl::ParameterSet ps = ConceptualMapGrounding::parameters(k);
  const std::size_t d = k.categoryIndexOrThrow("doubleoffice");
  // The site layer sets two computers for a double office.
  EXPECT_NEAR(ps.lookup("objects/lambda/doubleoffice/computer").value(), 2.0, 1e-12);
  EXPECT_NEAR(ps.lookup("objects/lambda/doubleoffice/computer").value(), k.objectClass("computer").lambda(d), 1e-12);
  // Unlisted pairs carry the knowledge's default, not the model's own fallback.
  const std::size_t b = k.categoryIndexOrThrow("bathroom"), r = k.categoryIndexOrThrow("robotlab");
  EXPECT_NEAR(ps.lookup("connectivity/bathroom/robotlab").value(), k.connectivity(b, r), 1e-12);
  EXPECT_NEAR(ps.lookup("shape/given_category/hallway/0").value(), k.property("shape").p(0, k.categoryIndexOrThrow("hallway")), 1e-12);
}

TEST(ConceptualMapGrounding, CategoryDomainComesFromTheKnowledgeBase) {
  // A knowledge base with other categories than the model file lists still grounds.
  const std::string yaml = R"(schema: loci-knowledge/1
categories: [corridor, office, lab]
connectivity: {default: 0.2, corridor: {office: 1, lab: 0.5}}
properties:
  shape: {values: [elongated, rectangular, square], default: uniform, given: {corridor: [0.8, 0.1, 0.1]}}
  size: {values: [small, medium, large], default: uniform}
  appearance: {values: [anteroom, bathroom, hallway, kitchen, lab, meetingroom, office], default: uniform}
objects:
  default_presence: 0.1
  classes:
    computer: {given: {office: 0.6, lab: 0.9}}
detectors:
  default: {true_positive: 0.8, true_negative: 0.8}
)";
  const KnowledgeBase kb = KnowledgeBase::fromTexts({{"three.yaml", yaml}});
  const DefaultKnowledge& k = kb.knowledge();
  MapState m(&k);
  m.applyAll({place(1, 0, 0), placeFrom(2, 1, true), placeFrom(3, 2), label(1, "shape", "elongated", 0.9),
              count(3, "computer", 2)});
  ASSERT_EQ(m.segmentation().links().size(), 1u);
  const dsl::GroundModel grounded = ConceptualMapGrounding::ground(k, m);
  const ConceptualMapGraph direct = ConceptualMapGraph::build(k, m);
  const InferenceResult a = JunctionTree().run(direct.graph());
  const InferenceResult b = JunctionTree().run(grounded.graph);
  for (VarId v = 0; v < direct.graph().numVariables(); ++v) {
    const auto w = grounded.graph.find(direct.graph().variable(v).name());
    ASSERT_TRUE(w);
    EXPECT_EQ(grounded.graph.variable(*w).states(), direct.graph().variable(v).states());
    for (std::size_t s = 0; s < a.marginals[v].size(); ++s) EXPECT_NEAR(a.marginals[v][s], b.marginals[*w][s], 1e-9);
  }
}

// P(k reported | n present) of the detector model, written out independently.
double binom(std::size_t k, std::size_t n, double p) {
  if (k > n) return 0.0;
  double c = 1.0;
  for (std::size_t i = 0; i < k; ++i) c = c * static_cast<double>(n - i) / static_cast<double>(i + 1);
  return c * std::pow(p, static_cast<double>(k)) * std::pow(1.0 - p, static_cast<double>(n - k));
}
double reportLikelihood(std::size_t k, std::size_t n, double tp, double tn) {
  return tn * binom(k, n, tp) + (k > 0 ? (1.0 - tn) * binom(k - 1, n, tp) : 0.0);
}
// sum_n Poisson(n; lambda) P(k | n) over 0..4 and the tail mass at n = 5.
double evidenceUnderCategory(std::size_t k, double lambda, double tp, double tn) {
  double total = 0.0, mass = 0.0;
  for (std::size_t n = 0; n < 5; ++n) {
    const double p = std::exp(-lambda) * std::pow(lambda, static_cast<double>(n)) / std::tgamma(static_cast<double>(n) + 1.0);
    mass += p;
    total += p * reportLikelihood(k, n, tp, tn);
  }
  return total + (1.0 - mass) * reportLikelihood(k, 5, tp, tn);
}

double ratioDoubleOverProfessor(const DefaultKnowledge& k, std::size_t computers) {
  ConceptualMap m(k);
  m.applyAll({place(1, 0, 0), placeFrom(2, 1), count(1, "computer", computers == 0 ? 0 : 1),
              count(2, "computer", computers == 0 ? 0 : computers - 1)});
  const AreaId a = m.areas().at(0);
  const auto b = m.categoryBelief(a);
  return b[k.categoryIndexOrThrow("doubleoffice")] / b[k.categoryIndexOrThrow("professorsoffice")];
}

TEST(ConceptualMapBeliefs, TwoComputersLeanToDoubleOffice) {
  const KnowledgeBase kb = siteKb();
  const DefaultKnowledge& k = kb.knowledge();
  const DetectorModel& det = k.detector("computer");
  const double lDouble = k.objectClass("computer").lambda(k.categoryIndexOrThrow("doubleoffice"));
  const double lProf = k.objectClass("computer").lambda(k.categoryIndexOrThrow("professorsoffice"));
  for (std::size_t computers : {0u, 1u, 2u, 3u}) {
    // Everything else about the two categories is the same in the knowledge, so their
    // odds are the ratio of the computer evidence under each.
    const double expected = evidenceUnderCategory(computers, lDouble, det.truePositive, det.trueNegative) /
                            evidenceUnderCategory(computers, lProf, det.truePositive, det.trueNegative);
    EXPECT_NEAR(ratioDoubleOverProfessor(k, computers), expected, 1e-6 * expected) << computers;
  }
  EXPECT_GT(ratioDoubleOverProfessor(k, 2), 1.0);
  EXPECT_GT(ratioDoubleOverProfessor(k, 2), ratioDoubleOverProfessor(k, 1));
  EXPECT_GT(ratioDoubleOverProfessor(k, 1), ratioDoubleOverProfessor(k, 0));
}

double officeMass(const DefaultKnowledge& k, const std::vector<double>& b) {
  return b[k.categoryIndexOrThrow("singleoffice")] + b[k.categoryIndexOrThrow("doubleoffice")] +
         b[k.categoryIndexOrThrow("professorsoffice")];
}

TEST(ConceptualMapBeliefs, OfficeNextToCorridorStrengthensBoth) {
  const KnowledgeBase kb = defaultKb();
  const DefaultKnowledge& k = kb.knowledge();
  const std::vector<InstanceUpdate> evidence = {label(1, "appearance", "office", 0.7), label(2, "size", "medium", 0.6),
                                                label(4, "shape", "elongated", 0.7), label(5, "appearance", "hallway", 0.7)};
  auto run = [&](bool linked) {
    ConceptualMap m(k);
    std::vector<InstanceUpdate> us = {place(1, 0, 0), placeFrom(2, 1), place(4, 3, 0), placeFrom(5, 4)};
    if (linked) {
      us.push_back(place(3, 2, 0, true));
      us.push_back(edge(2, 3));
      us.push_back(edge(3, 4));
    }
    us.insert(us.end(), evidence.begin(), evidence.end());
    m.applyAll(us);
    const AreaId office = *m.state().segmentation().areaOf(1), hall = *m.state().segmentation().areaOf(4);
    EXPECT_EQ(m.state().segmentation().links().size(), linked ? 1u : 0u);
    return std::pair{officeMass(k, m.categoryBelief(office)),
                     m.categoryBelief(hall)[k.categoryIndexOrThrow("hallway")]};
  };
  const auto [officeAlone, hallAlone] = run(false);
  const auto [officeLinked, hallLinked] = run(true);
  EXPECT_GT(officeAlone, 0.5);
  EXPECT_GT(hallAlone, 0.3);
  EXPECT_GT(officeLinked, officeAlone);
  EXPECT_GT(hallLinked, hallAlone);
}

TEST(ConceptualMapQueries, PresenceAndCountsAgreeWithTheKnowledge) {
  const KnowledgeBase kb = siteKb();
  const DefaultKnowledge& k = kb.knowledge();
  ConceptualMap m(k);
  m.applyAll(threeAreas());
  for (const auto& c : k.categories())
    for (const auto& o : k.objectClasses())
      EXPECT_NEAR(m.presenceGivenCategory(o.name(), c), 1.0 - std::exp(-o.lambda(k.categoryIndexOrThrow(c))), 1e-12);
  // P(present in area) = sum_c P(c) P(n >= 1 | c, no report) for classes without reports:
  // the count hangs off the category alone.
  for (AreaId a : m.areas()) {
    const auto cat = m.categoryBelief(a);
    const AreaObjectEvidence ev = m.state().objectEvidence(a, "robot");
    ASSERT_TRUE(ev.empty());
    double expected = 0.0;
    for (std::size_t c = 0; c < cat.size(); ++c) expected += cat[c] * k.objectClass("robot").presence(c);
    EXPECT_NEAR(m.presence(a, "robot"), expected, 1e-7);
    const auto counts = m.countBelief(a, "robot");
    EXPECT_EQ(counts.size(), 6u);
    EXPECT_NEAR(m.presence(a, "robot"), 1.0 - counts[0], 1e-12);
  }
}

TEST(ConceptualMapQueries, MapLabellingIsTheExactMarginalMap) {
  const KnowledgeBase kb = siteKb();
  const DefaultKnowledge& k = kb.knowledge();
  ConceptualMap m(k);
  m.applyAll(threeAreas());
  const MapLabelling l = m.mapLabelling();
  EXPECT_TRUE(l.exact);
  // Brute force over the categories of the three areas, the leaves summed out by JT:
  // the joint of the category variables is prod of JT clique marginals on a chain,
  // here computed as exp(logZ of the graph with the categories clamped).
  const ConceptualMapGraph& g = m.graph();
  const std::vector<AreaId> areas = m.areas();
  ASSERT_EQ(areas.size(), 3u);
  double best = -1e300;
  std::vector<std::size_t> arg;
  const std::size_t n = k.numCategories();
  for (std::size_t x = 0; x < n * n * n; ++x) {
    const std::vector<std::size_t> s = {x % n, (x / n) % n, x / (n * n)};
    Evidence e;
    for (std::size_t i = 0; i < 3; ++i) e.clamp(g.categoryVar(areas[i]), s[i]);
    const double lz = JunctionTree().run(g.graph(), e).logZ.value();
    if (lz > best + 1e-12) best = lz, arg = s;
  }
  for (std::size_t i = 0; i < 3; ++i) EXPECT_EQ(l.category.at(areas[i]), arg[i]);
}

}  // namespace
}  // namespace loci
