// The shipped spatial-axioms model: grounding counts (formulas stated below), and
// marginals of small groundings against an independent direct enumeration of the
// twelve axioms written out in C++ here (not through the model language).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "dsl/ground/grounder.h"
#include "dsl/parser/parse.h"
#include "dsl/semantic/semantic.h"
#include "engine/exact/brute_force.h"

namespace loci::dsl {
namespace {

Model axiomModel() { return checkModel(loadModels({std::string(LOCI_SOURCE_DIR) + "/models/spatial_axioms.loci"})); }

std::string objectName(std::size_t i) { return std::string(1, static_cast<char>('A' + i)); }

Instances scene(std::size_t n, std::size_t bases) {
  Instances in;
  for (std::size_t i = 0; i < n; ++i) in.addInstance("Object", objectName(i));
  // The last `bases` objects are base objects.
  for (std::size_t i = n - bases; i < n; ++i) in.addRelation("base", {objectName(i)});
  return in;
}

// Counts, with n objects of which b are base objects and m = n - b are not:
//   variables On, On_t, In:        m(n-1) each (x != y, x not base)
//   (3), (4) antisymmetry:         m(m-1)      (both atoms must exist)
//   (5) On -> On_t:                m(n-1)
//   (6)-(9) transitivity/interch.: m(m-1)(n-1) (x, y non-base, x != y, z != y; z = x
//                                               stays: the conclusion is false there)
//   (10) support requirement:      m(n-1)
//   (11) base requirement:         m
//   (12)-(14) hierarchy:           m(n-1)(n-2) (x non-base; y, z != x; y != z)
// Groundings where the formula folds to true (an antecedent atom that does not exist)
// give no factor.
TEST(AxiomModel, GroundingCountsFollowTheFormula) {
  const Model model = axiomModel();
  for (std::size_t n = 2; n <= 7; ++n) {
    for (std::size_t b = 0; b <= 2 && b < n; ++b) {
      const std::size_t m = n - b;
      GroundModel g = Grounder().ground(model, scene(n, b));
      const auto& r = g.report;
      SCOPED_TRACE("n=" + std::to_string(n) + " b=" + std::to_string(b));
      for (const char* v : {"On", "On_t", "In"}) EXPECT_EQ(r.find(v)->variables, m * (n - 1));
      EXPECT_EQ(r.find("ax3_on_t_antisymmetric")->factors, m * (m - 1));
      EXPECT_EQ(r.find("ax4_in_antisymmetric")->factors, m * (m - 1));
      EXPECT_EQ(r.find("ax5_on_implies_on_t")->factors, m * (n - 1));
      for (const char* a : {"ax6_on_t_transitive", "ax7_in_transitive", "ax8_generous_containment",
                            "ax9_containment_gives_support"})
        EXPECT_EQ(r.find(a)->factors, m * (m - 1) * (n - 1)) << a;
      EXPECT_EQ(r.find("ax10_support_requirement")->factors, m * (n - 1));
      EXPECT_EQ(r.find("ax11_base_requirement")->factors, m);
      for (const char* a : {"ax12_unique_support", "ax13_on_t_hierarchy", "ax14_in_hierarchy"})
        EXPECT_EQ(r.find(a)->factors, m * (n - 1) * (n - 2)) << a;
      // Auxiliary variables are only for the wide existentials and stay linear in
      // their literal count; no table exceeds maxVars + 1 variables.
      std::size_t auxVars = 0;
      for (const auto& row : r.rows) auxVars += row.auxVariables;
      EXPECT_EQ(g.graph.numVariables(), 3 * m * (n - 1) + auxVars);
      EXPECT_LE(r.find("ax10_support_requirement")->auxVariables, m * (n - 1) * 3 * n);
      for (const auto& f : g.graph.factors()) EXPECT_LE(f.arity(), 9u);
    }
  }
}

// The twelve axioms evaluated directly on a state of the relation arrays.
struct DirectAxioms {
  std::size_t n;
  std::vector<bool> base;
  bool exists(std::size_t x, std::size_t y) const { return x != y && !base[x]; }

  bool holds(const std::vector<std::vector<int>>& on, const std::vector<std::vector<int>>& ont,
             const std::vector<std::vector<int>>& in) const {
    auto On = [&](std::size_t x, std::size_t y) { return exists(x, y) && on[x][y]; };
    auto Ont = [&](std::size_t x, std::size_t y) { return exists(x, y) && ont[x][y]; };
    auto In = [&](std::size_t x, std::size_t y) { return exists(x, y) && in[x][y]; };
    for (std::size_t x = 0; x < n; ++x)
      for (std::size_t y = 0; y < n; ++y) {
        if (Ont(x, y) && Ont(y, x)) return false;               // (3)
        if (In(x, y) && In(y, x)) return false;                 // (4)
        if (On(x, y) && !Ont(x, y)) return false;               // (5)
        bool support = On(x, y);                                // (10)
        for (std::size_t z = 0; z < n; ++z) {
          if (Ont(x, y) && Ont(y, z) && !Ont(x, z)) return false;  // (6)
          if (In(x, y) && In(y, z) && !In(x, z)) return false;     // (7)
          if (Ont(x, y) && In(y, z) && !In(x, z)) return false;    // (8)
          if (In(x, y) && Ont(y, z) && !Ont(x, z)) return false;   // (9)
          support = support || (On(x, z) && Ont(z, y)) || (In(x, z) && Ont(z, y));
          if (y != z) {
            if (On(x, y) && On(x, z)) return false;                                   // (12)
            if (Ont(x, y) && Ont(x, z) && !(Ont(y, z) || Ont(z, y))) return false;  // (13)
            if (In(x, y) && In(x, z) && !(In(y, z) || In(z, y))) return false;      // (14)
          }
        }
        if (Ont(x, y) && !support) return false;
      }
    for (std::size_t x = 0; x < n; ++x) {  // (11), base objects exempt
      if (base[x]) continue;
      bool some = false;
      for (std::size_t y = 0; y < n; ++y) some = some || Ont(x, y) || In(x, y);
      if (!some) return false;
    }
    return true;
  }
};

void checkAgainstDirect(std::size_t n, std::size_t b, std::size_t maxVars, unsigned seed, bool dedupe = false) {
  const Model model = axiomModel();
  Instances in = scene(n, b);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.05, 0.95);
  std::map<std::string, double> pOn, pIn;
  DirectAxioms ax{n, std::vector<bool>(n, false)};
  for (std::size_t i = n - b; i < n; ++i) ax.base[i] = true;
  // Perceived values for every existing On/In pair.
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t x = 0; x < n; ++x)
    for (std::size_t y = 0; y < n; ++y)
      if (ax.exists(x, y)) pairs.emplace_back(x, y);
  std::vector<double> perOn(pairs.size()), perIn(pairs.size());
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    perOn[k] = u(rng);
    perIn[k] = u(rng);
    in.addObservation("perceived_On", {objectName(pairs[k].first), objectName(pairs[k].second)}, perOn[k]);
    in.addObservation("perceived_In", {objectName(pairs[k].first), objectName(pairs[k].second)}, perIn[k]);
  }
  GrounderParams gp;
  gp.formulas.maxVars = maxVars;
  gp.dropDuplicateHardFactors = dedupe;
  GroundModel g = Grounder(gp).ground(model, in);
  if (maxVars <= 5) {
    EXPECT_GT(g.graph.numVariables(), 3 * pairs.size()) << "no auxiliary variables were made";
  }

  // Direct enumeration over the 3 * |pairs| relation values.
  const std::size_t k = pairs.size();
  const std::size_t nv = 3 * k;
  std::vector<double> pTrue(nv, 0.0);
  double total = 0.0;
  std::vector<std::vector<int>> on(n, std::vector<int>(n)), ont = on, inn = on;
  for (std::size_t s = 0; s < (std::size_t{1} << nv); ++s) {
    for (std::size_t i = 0; i < k; ++i) {
      on[pairs[i].first][pairs[i].second] = (s >> i) & 1;
      ont[pairs[i].first][pairs[i].second] = (s >> (k + i)) & 1;
      inn[pairs[i].first][pairs[i].second] = (s >> (2 * k + i)) & 1;
    }
    if (!ax.holds(on, ont, inn)) continue;
    double w = 1.0;
    for (std::size_t i = 0; i < k; ++i) {
      w *= ((s >> i) & 1) ? perOn[i] : 1.0 - perOn[i];
      w *= ((s >> (2 * k + i)) & 1) ? perIn[i] : 1.0 - perIn[i];
    }
    total += w;
    for (std::size_t v = 0; v < nv; ++v)
      if ((s >> v) & 1) pTrue[v] += w;
  }
  if (b == 0) {
    // Without base objects the literal axioms are unsatisfiable: On_t is a strict
    // order on finitely many objects, and its minimal element has no support (11).
    EXPECT_EQ(total, 0.0);
    EXPECT_THROW(BruteForce().run(g.graph), InconsistentEvidence);
    return;
  }
  ASSERT_GT(total, 0.0);
  InferenceResult r = BruteForce().run(g.graph);
  const char* names[3] = {"On", "On_t", "In"};
  for (std::size_t t = 0; t < 3; ++t)
    for (std::size_t i = 0; i < k; ++i) {
      const std::string name =
          std::string(names[t]) + "(" + objectName(pairs[i].first) + "," + objectName(pairs[i].second) + ")";
      const VarId v = g.graph.id(name);
      EXPECT_NEAR(r.marginals[v][1], pTrue[t * k + i] / total, 1e-9) << name;
    }
  // log Z: the auxiliaries are deterministic, so Z is the direct total.
  ASSERT_TRUE(r.logZ.has_value());
  EXPECT_NEAR(*r.logZ, std::log(total), 1e-9);
}

TEST(AxiomModel, MarginalsEqualDirectEnumerationThreeObjectsOneBase) { checkAgainstDirect(3, 1, 8, 1); }
TEST(AxiomModel, WithoutBaseObjectsBothAgreeTheAxiomsAreUnsatisfiable) { checkAgainstDirect(3, 0, 8, 2); }
TEST(AxiomModel, MarginalsEqualDirectEnumerationFourObjectsTwoBases) { checkAgainstDirect(4, 2, 8, 3); }
// Small maxVars forces auxiliary chains for (10) and (11): the marginals must not move.
TEST(AxiomModel, AuxiliaryChainsKeepMarginalsExact) {
  checkAgainstDirect(3, 1, 3, 4);
  checkAgainstDirect(4, 2, 5, 5);
}

// Dropping duplicate hard tables: (3), (4) are symmetric in x <-> y and (12)-(14) in
// y <-> z, so half of their bindings repeat a table; (6) and (7) with z = x fold to !R(x,y) | !R(y,x), which the
// binding (y, x, y) repeats, m(m-1)/2 times. Nothing else repeats within a formula.
// The marginals stay exact.
TEST(AxiomModel, DuplicateHardTablesDroppedKeepMarginalsExact) {
  const Model model = axiomModel();
  GrounderParams gp;
  gp.dropDuplicateHardFactors = true;
  for (std::size_t n = 3; n <= 6; ++n) {
    const std::size_t b = 1 + n % 2, m = n - b;
    const GroundModel all = Grounder().ground(model, scene(n, b)), kept = Grounder(gp).ground(model, scene(n, b));
    for (const auto& row : all.report.rows) {
      const std::string& t = row.templateName;
      std::size_t expected = row.factors;
      if (t == "ax3_on_t_antisymmetric" || t == "ax4_in_antisymmetric" || t == "ax12_unique_support" ||
          t == "ax13_on_t_hierarchy" || t == "ax14_in_hierarchy")
        expected = row.factors / 2;
      if (t == "ax6_on_t_transitive" || t == "ax7_in_transitive") expected = row.factors - m * (m - 1) / 2;
      EXPECT_EQ(kept.report.find(t)->factors, expected) << t << " n=" << n;
    }
    EXPECT_EQ(kept.graph.numFactors(), kept.provenance.size());
  }
  checkAgainstDirect(3, 1, 8, 6, true);
  checkAgainstDirect(4, 2, 8, 7, true);
  checkAgainstDirect(4, 2, 5, 8, true);
}

TEST(AxiomModel, FewerThanTwoObjectsIsInconsistent) {
  // A single non-base object can be supported by nothing: (11) fails.
  EXPECT_THROW(Grounder().ground(axiomModel(), scene(1, 0)), GroundingError);
}

}  // namespace
}  // namespace loci::dsl
