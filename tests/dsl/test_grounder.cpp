// Grounding: chain-graph normalisation, poisson/function/potential tables, weighted
// formulas through auxiliary chains, all against independent computations; JSON
// instance errors name their path.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

#include "dsl/ground/grounder.h"
#include "dsl/parser/parse.h"
#include "dsl/semantic/semantic.h"
#include "engine/exact/brute_force.h"

namespace loci::dsl {
namespace {

Model compile(const std::string& text) { return checkModel(parseModel(text, "test.loci")); }

std::string list(const std::vector<double>& v) {
  std::ostringstream os;
  os.precision(17);
  os << "[";
  for (std::size_t i = 0; i < v.size(); ++i) os << (i ? ", " : "") << v[i];
  os << "]";
  return os.str();
}

// LWF: component {x, y} with parent p; z is a cpt child of x. The joint is
//   P(p) * [px(x,p) py(y,p) xy(x,y) / Z(p)] * P(z | x).
TEST(ChainGraph, ComponentWithParentsIsNormalisedPerParentConfiguration) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.1, 3.0);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<double> px(4), py(4), xy(4);
    for (auto* t : {&px, &py, &xy})
      for (auto& x : *t) x = u(rng);
    const double prior = std::uniform_real_distribution<double>(0.1, 0.9)(rng);
    const double z0 = std::uniform_real_distribution<double>(0.1, 0.9)(rng);
    const double z1 = std::uniform_real_distribution<double>(0.1, 0.9)(rng);
    const std::string text = "domain C = {a, b};\ntype T;\nvar p(t: T): C;\nvar x(t: T): bool;\nvar y(t: T): bool;\n"
                             "var z(t: T): bool;\n"
                             "cpt prior: p(t) for t: T { " + list({prior, 1 - prior}) + " }\n"
                             "potential px: x(t) | p(t) for t: T { " + list(px) + " }\n"
                             "potential py: y(t) | p(t) for t: T { " + list(py) + " }\n"
                             "potential xy: x(t), y(t) for t: T { " + list(xy) + " }\n"
                             "cpt zx: z(t) | x(t) for t: T { false: " + list({1 - z0, z0}) + " true: " +
                             list({1 - z1, z1}) + " }\n";
    Instances in;
    in.addInstance("T", "t1");
    GroundModel g = Grounder().ground(compile(text), in);
    InferenceResult r = BruteForce().run(g.graph);
    // Independent joint.
    double pp[2] = {prior, 1 - prior};
    double mx = 0, my = 0, mz = 0, mp1 = 0, total = 0;
    for (int p = 0; p < 2; ++p) {
      double zp = 0;
      for (int x = 0; x < 2; ++x)
        for (int y = 0; y < 2; ++y) zp += px[x + 2 * p] * py[y + 2 * p] * xy[x + 2 * y];
      for (int x = 0; x < 2; ++x)
        for (int y = 0; y < 2; ++y)
          for (int z = 0; z < 2; ++z) {
            const double pzx = x ? (z ? z1 : 1 - z1) : (z ? z0 : 1 - z0);
            const double w = pp[p] * px[x + 2 * p] * py[y + 2 * p] * xy[x + 2 * y] / zp * pzx;
            total += w;
            mx += x * w;
            my += y * w;
            mz += z * w;
            mp1 += p * w;
          }
    }
    EXPECT_NEAR(total, 1.0, 1e-12);  // a chain graph defines a normalised joint
    EXPECT_NEAR(std::exp(*r.logZ), 1.0, 1e-9);
    EXPECT_NEAR(r.marginals[g.graph.id("x(t1)")][1], mx, 1e-9);
    EXPECT_NEAR(r.marginals[g.graph.id("y(t1)")][1], my, 1e-9);
    EXPECT_NEAR(r.marginals[g.graph.id("z(t1)")][1], mz, 1e-9);
    // The child component does not change the parent's prior.
    EXPECT_NEAR(r.marginals[g.graph.id("p(t1)")][1], 1 - prior, 1e-9);
    EXPECT_NEAR(mp1, 1 - prior, 1e-12);
    const auto* row = g.report.find("(chain normalisers)");
    ASSERT_NE(row, nullptr);
    EXPECT_EQ(row->factors, 1u);  // only {x, y} needs 1/Z(p); z | x is a cpt
  }
}

TEST(ChainGraph, DirectedCycleThroughComponentsIsRefused) {
  // a -> b (cpt), b - c (potential), c -> a (cpt): no template cycle, but the
  // components {a} and {b, c} point at each other.
  const std::string text =
      "type T;\nvar a(t: T): bool;\nvar b(t: T): bool;\nvar c(t: T): bool;\n"
      "cpt ba: b(t) | a(t) for t: T { false: [0.5, 0.5] true: [0.5, 0.5] }\n"
      "potential bc: b(t), c(t) for t: T { [1, 2, 3, 4] }\n"
      "cpt ac: a(t) | c(t) for t: T { false: [0.5, 0.5] true: [0.5, 0.5] }\n";
  Instances in;
  in.addInstance("T", "t1");
  EXPECT_THROW(Grounder().ground(compile(text), in), GroundingError);
}

TEST(ChainGraph, InfeasibleNormalisationIsRefused) {
  const std::string text =
      "domain D = 0..9;\ntype T;\nvar p(t: T): D;\nvar x(t: T): D;\n"
      "potential px: x(t) | p(t) for t: T { default: 1 }\n"
      "potential xx: x(s), x(t) for s: T, t: T where s != t { default: 1 }\n";
  Instances in;
  for (int i = 0; i < 8; ++i) in.addInstance("T", "t" + std::to_string(i));
  GrounderParams gp;
  gp.maxComponentStates = 1000;
  EXPECT_THROW(Grounder(gp).ground(compile(text), in), ModelTooLarge);
}

double truncatedPoisson(double lambda, int k, int last) {
  auto pmf = [&](int j) { return std::pow(lambda, j) * std::exp(-lambda) / std::tgamma(j + 1.0); };
  if (k < last) return pmf(k);
  double s = 0;
  for (int j = 0; j < last; ++j) s += pmf(j);
  return 1 - s;
}

TEST(Tables, PoissonWithTailMassAndDeterministicFunction) {
  const std::string text =
      "domain Cat = {office, corridor};\ndomain N = 0..4;\ntype Area;\n"
      "var cat(a: Area): Cat;\nvar n(a: Area): N;\nvar has(a: Area): bool;\n"
      "const office_rate = 2.0;\n"
      "cpt prior: cat(a) for a: Area { [0.4, 0.6] }\n"
      "poisson count: n(a) | cat(a) for a: Area { office: office_rate, corridor: param(\"lambda/{a}/corridor\") }\n"
      "function some: has(a) | n(a) for a: Area { 0: false; default: true }\n";
  Instances in;
  in.addInstance("Area", "hall");
  ParameterSet ps = ParameterSet::fromText("lambda:\n  hall:\n    corridor: 0.5\n");
  GroundModel g = Grounder().ground(compile(text), in, &ps);
  InferenceResult r = BruteForce().run(g.graph);
  const VarId n = g.graph.id("n(hall)");
  double sum = 0;
  for (int k = 0; k <= 4; ++k) {
    const double expected = 0.4 * truncatedPoisson(2.0, k, 4) + 0.6 * truncatedPoisson(0.5, k, 4);
    EXPECT_NEAR(r.marginals[n][k], expected, 1e-12) << k;
    sum += expected;
  }
  EXPECT_NEAR(sum, 1.0, 1e-12);
  EXPECT_NEAR(r.marginals[g.graph.id("has(hall)")][1], 1 - r.marginals[n][0], 1e-12);
  // Without the parameter file the reference cannot be resolved: a clear error.
  EXPECT_THROW(Grounder().ground(compile(text), in), GroundingError);
}

TEST(Tables, KeyedPotentialWithDefaultOverAdjacentAreas) {
  const std::string text =
      "domain Cat = {office, corridor};\ntype Area;\nrelation adjacent(Area, Area);\n"
      "var cat(a: Area): Cat;\n"
      "potential link: cat(a), cat(b) for a: Area, b: Area where adjacent(a, b) {\n"
      "  (office, corridor): 3.0\n  (corridor, office): 3.0\n  default: 1.0\n}\n";
  Instances in;
  in.addInstance("Area", "r1");
  in.addInstance("Area", "r2");
  in.addRelation("adjacent", {"r1", "r2"});
  GroundModel g = Grounder().ground(compile(text), in);
  ASSERT_EQ(g.graph.numFactors(), 1u);
  // P(r1 = office) = (1 + 3) / (1 + 3 + 3 + 1).
  InferenceResult r = BruteForce().run(g.graph);
  EXPECT_NEAR(r.marginals[g.graph.id("cat(r1)")][0], 0.5, 1e-12);
  EXPECT_NEAR(std::exp(*r.logZ), 8.0, 1e-9);
  EXPECT_EQ(g.provenance[0].templateName(), "link");
  EXPECT_EQ(g.provenance[0].bindings, "a=r1, b=r2");
  EXPECT_EQ(g.provenance[0].pos().line, 5u);
}

// Weighted formulas with a wide existential: the auxiliary chain gives the same
// marginals and log Z as an independent enumeration of the formulas.
TEST(Formulas, WeightedExistentialThroughAuxiliariesMatchesDirectSemantics) {
  const std::string text =
      "type T;\nrelation r(T, T);\nvar s(x: T): bool;\nvar q(x: T): bool;\n"
      "formula w1 weight 0.7: forall x: T. q(x) <-> exists y: T where r(x, y). s(y) & !q(y);\n"
      "formula w2 prob 0.8: forall x: T. s(x) | q(x);\n";
  const Model model = compile(text);
  std::mt19937 rng(11);
  for (int trial = 0; trial < 2; ++trial) {
    const int n = 4;
    Instances in;
    std::vector<std::vector<int>> rel(n, std::vector<int>(n, 0));
    for (int i = 0; i < n; ++i) in.addInstance("T", "t" + std::to_string(i));
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        if (rng() % 3 != 0) {
          rel[i][j] = 1;
          in.addRelation("r", {"t" + std::to_string(i), "t" + std::to_string(j)});
        }
    GrounderParams gp;
    gp.formulas.maxVars = 3;
    GroundModel g = Grounder(gp).ground(model, in);
    InferenceResult res = BruteForce().run(g.graph);
    // Direct: s in bits 0..n-1, q in bits n..2n-1.
    double total = 0;
    std::vector<double> ps(n, 0), pq(n, 0);
    for (int st = 0; st < (1 << (2 * n)); ++st) {
      auto s = [&](int i) { return (st >> i) & 1; };
      auto q = [&](int i) { return (st >> (n + i)) & 1; };
      double w = 1;
      for (int x = 0; x < n; ++x) {
        bool ex = false;
        for (int y = 0; y < n; ++y) ex = ex || (rel[x][y] && s(y) && !q(y));
        w *= (bool(q(x)) == ex) ? std::exp(0.7) : 1.0;
        w *= (s(x) || q(x)) ? 0.8 : 0.2;
      }
      total += w;
      for (int i = 0; i < n; ++i) {
        ps[i] += s(i) * w;
        pq[i] += q(i) * w;
      }
    }
    EXPECT_NEAR(*res.logZ, std::log(total), 1e-9);
    for (int i = 0; i < n; ++i) {
      EXPECT_NEAR(res.marginals[g.graph.id("s(t" + std::to_string(i) + ")")][1], ps[i] / total, 1e-9);
      EXPECT_NEAR(res.marginals[g.graph.id("q(t" + std::to_string(i) + ")")][1], pq[i] / total, 1e-9);
    }
    EXPECT_GT(g.report.find("w1")->auxVariables, 0u);
  }
}

TEST(Instances, JsonErrorsNameThePath) {
  const Model model = compile(
      "type Object;\nrelation base(Object);\nvar On(x: Object, y: Object): bool where x != y & !base(x);\n"
      "evidence seen(x: Object, y: Object) -> On(x, y);\n");
  auto groundJson = [&](const char* text) { return Grounder().ground(model, Instances::fromJson(nlohmann::json::parse(text))); };
  auto pathOf = [&](const char* text) -> std::string {
    try {
      groundJson(text);
    } catch (const DataError& e) {
      return e.path();
    }
    return "(no error)";
  };
  EXPECT_EQ(pathOf(R"({"instances": {"Thing": ["A"]}})"), "/instances/Thing");
  EXPECT_EQ(pathOf(R"({"instances": {"Object": ["A", "A"]}})"), "/instances/Object/1");
  EXPECT_EQ(pathOf(R"({"instances": {"Object": ["A"]}, "relations": {"base": [["B"]]}})"), "/relations/base/0/0");
  EXPECT_EQ(pathOf(R"({"instances": {"Object": ["A"]}, "relations": {"base": [["A", "A"]]}})"), "/relations/base/0");
  EXPECT_EQ(pathOf(R"({"instances": {"Object": ["A"]}, "relations": {"near": [["A"]]}})"), "/relations/near");
  EXPECT_EQ(pathOf(R"({"instances": {"Object": ["A", "B"]},
                       "evidence": {"seen": [{"args": ["A", "B"], "p": 1.5}]}})"), "/evidence/seen/0/p");
  EXPECT_EQ(pathOf(R"({"instances": {"Object": ["A", "B"]}, "relations": {"base": ["B"]},
                       "evidence": {"seen": [{"args": ["A", "B"], "p": 0.5}, {"args": ["B", "A"], "p": 0.5}]}})"),
            "/evidence/seen/1");
  EXPECT_EQ(pathOf(R"({"instances": {"Object": ["A", "B"]}, "evidence": {"seen": [{"args": ["A"], "p": 0.5}]}})"),
            "/evidence/seen/0/args");
  // A good file grounds: base B exempts On(B,A); the evidence gives [1-p, p].
  GroundModel g = groundJson(R"({"instances": {"Object": ["A", "B"]}, "relations": {"base": ["B"]},
                                 "evidence": {"seen": [{"args": ["A", "B"], "p": 0.25}]}})");
  ASSERT_EQ(g.graph.numVariables(), 1u);
  EXPECT_EQ(g.graph.variable(0).name(), "On(A,B)");
  ASSERT_EQ(g.graph.numFactors(), 1u);
  EXPECT_NEAR(g.graph.factor(0)[1], 0.25, 1e-15);
  EXPECT_EQ(g.provenance[0].role, FactorRole::Evidence);
}

}  // namespace
}  // namespace loci::dsl
