// The axiom checker itself, on hand-built consistent and inconsistent scenes and on
// exhaustive enumeration of tiny worlds whose models are counted by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <set>

#include "tests/support/spatial_axioms_checker.h"

namespace loci::testing {
namespace {

// A = 0 (book), B = 1 (box), C = 2 (table, base): the book in the box on the table.
AxiomWorld bookInBoxOnTable() {
  AxiomWorld w(3);
  w.base[2] = true;
  w.on[0][1] = w.on[1][2] = true;
  w.in[0][1] = true;
  w.ont[0][1] = w.ont[1][2] = w.ont[0][2] = true;
  return w;
}

std::set<int> failing(const AxiomWorld& w) {
  std::set<int> s;
  for (const auto& v : checkSpatialAxioms(w)) s.insert(v.axiom);
  return s;
}

bool reports(const AxiomWorld& w, int axiom, std::vector<std::size_t> binding) {
  const auto vs = checkSpatialAxioms(w);
  return std::any_of(vs.begin(), vs.end(), [&](const AxiomViolation& v) { return v.axiom == axiom && v.binding == binding; });
}

TEST(SpatialAxiomsChecker, ConsistentScenesPass) {
  EXPECT_TRUE(satisfiesSpatialAxioms(bookInBoxOnTable()));
  AxiomWorld stack(3);  // A on B on C
  stack.base[2] = true;
  stack.on[0][1] = stack.on[1][2] = true;
  stack.ont[0][1] = stack.ont[1][2] = stack.ont[0][2] = true;
  EXPECT_TRUE(satisfiesSpatialAxioms(stack));
  AxiomWorld generous(3);  // A on B in C: (8) puts A in C, (9) puts A transitively on C
  generous.base[2] = true;
  generous.on[0][1] = true;
  generous.ont[0][1] = true;
  generous.in[1][2] = generous.in[0][2] = true;
  generous.ont[1][2] = false;
  EXPECT_TRUE(satisfiesSpatialAxioms(generous)) << ::testing::PrintToString(checkSpatialAxioms(generous));
}

TEST(SpatialAxiomsChecker, EachBrokenAxiomIsReportedWithItsBinding) {
  {
    AxiomWorld w = bookInBoxOnTable();
    w.ont[1][0] = true;  // box transitively on the book too
    EXPECT_TRUE(reports(w, 3, {0, 1}));
    EXPECT_TRUE(reports(w, 3, {1, 0}));
  }
  {
    AxiomWorld w = bookInBoxOnTable();
    w.in[1][0] = true;
    EXPECT_TRUE(reports(w, 4, {0, 1}));
  }
  {
    AxiomWorld w = bookInBoxOnTable();
    w.ont[1][2] = false;  // On(B,C) without On_t(B,C)
    EXPECT_TRUE(reports(w, 5, {1, 2}));
  }
  {
    AxiomWorld w = bookInBoxOnTable();
    w.ont[0][2] = false;  // On_t(A,B), On_t(B,C), not On_t(A,C)
    EXPECT_TRUE(reports(w, 6, {0, 1, 2}));
    EXPECT_TRUE(reports(w, 9, {0, 1, 2}));  // In(A,B) & On_t(B,C) as well
  }
  {
    AxiomWorld w(3);  // A in B in C without A in C
    w.in[0][1] = w.in[1][2] = true;
    w.base[2] = true;
    EXPECT_TRUE(reports(w, 7, {0, 1, 2}));
  }
  {
    AxiomWorld w(3);  // A on B, B in C, A not in C
    w.base[2] = true;
    w.on[0][1] = w.ont[0][1] = true;
    w.in[1][2] = true;
    EXPECT_TRUE(reports(w, 8, {0, 1, 2}));
    EXPECT_TRUE(reports(w, 9, {0, 1, 2}) == false);
  }
  {
    AxiomWorld w(2);  // On_t(A,C) out of nowhere
    w.base[1] = true;
    w.ont[0][1] = true;
    EXPECT_TRUE(reports(w, 10, {0, 1}));
    EXPECT_EQ(failing(w), std::set<int>{10});
  }
  {
    AxiomWorld w(2);  // A floats: no support at all
    w.base[1] = true;
    EXPECT_TRUE(reports(w, 11, {0}));
    EXPECT_EQ(failing(w), std::set<int>{11});
  }
  {
    AxiomWorld w(3);  // A directly on two things
    w.base[1] = w.base[2] = true;
    w.on[0][1] = w.on[0][2] = w.ont[0][1] = w.ont[0][2] = true;
    EXPECT_TRUE(reports(w, 12, {0, 1, 2}));
    EXPECT_TRUE(reports(w, 13, {0, 1, 2}));  // and the two bases are unordered
  }
  {
    AxiomWorld w(3);  // A in two unrelated containers
    w.base[1] = w.base[2] = true;
    w.in[0][1] = w.in[0][2] = true;
    EXPECT_EQ(failing(w), std::set<int>{14});
    EXPECT_TRUE(reports(w, 14, {0, 1, 2}));
    EXPECT_TRUE(reports(w, 14, {0, 2, 1}));
  }
  {
    AxiomWorld w = bookInBoxOnTable();
    w.on[2][0] = true;  // base as first argument
    EXPECT_TRUE(reports(w, 0, {2, 0}));
  }
}

TEST(SpatialAxiomsChecker, ReflexiveAtomsAreInconsistent) {
  AxiomWorld w = bookInBoxOnTable();
  w.ont[0][0] = true;
  EXPECT_TRUE(reports(w, 3, {0, 0}));
  AxiomWorld v = bookInBoxOnTable();
  v.in[1][1] = true;
  EXPECT_TRUE(reports(v, 4, {1, 1}));
  AxiomWorld u = bookInBoxOnTable();
  u.on[0][0] = true;
  EXPECT_TRUE(reports(u, 5, {0, 0}));
}

TEST(SpatialAxiomsChecker, InOneWayAndSupportTheOtherIsInconsistent) {
  // (8)/(9) with z = x: On_t(A,B) with In(B,A) forces In(A,A).
  AxiomWorld w(3);
  w.base[2] = true;
  w.on[0][1] = w.ont[0][1] = true;
  w.in[1][0] = true;
  w.ont[1][2] = w.on[1][2] = w.ont[0][2] = true;
  EXPECT_TRUE(reports(w, 8, {0, 1, 0}));
}

// Enumerate every assignment of the atoms whose first argument is not base and whose
// arguments differ (all other atoms false) and count the models.
std::size_t countModels(std::size_t n, const std::vector<bool>& base) {
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t x = 0; x < n; ++x)
    for (std::size_t y = 0; y < n; ++y)
      if (x != y && !base[x]) pairs.emplace_back(x, y);
  const std::size_t atoms = 3 * pairs.size();
  std::size_t models = 0;
  for (std::size_t mask = 0; mask < (std::size_t{1} << atoms); ++mask) {
    AxiomWorld w(n);
    w.base = base;
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const auto [x, y] = pairs[k];
      w.on[x][y] = (mask >> (3 * k)) & 1;
      w.in[x][y] = (mask >> (3 * k + 1)) & 1;
      w.ont[x][y] = (mask >> (3 * k + 2)) & 1;
    }
    if (satisfiesSpatialAxioms(w)) ++models;
  }
  return models;
}

TEST(SpatialAxiomsChecker, CountsModelsOfTinyWorldsAsDerivedByHand) {
  // One mobile object A and a base C: (10) makes On_t(A,C) equal On(A,C) (no third
  // object to pass through), (11) needs On_t or In: {On,On_t}, {On,On_t,In}, {In}.
  EXPECT_EQ(countModels(2, {false, true}), 3u);
  // Two mobile objects A, B and nothing else: (11) needs each supported or contained by
  // the other, (3)/(4) forbid both directions of the same relation, and
  // (8)/(9) with z = x forbid On_t(x,y) with In(y,x); so no model exists.
  EXPECT_EQ(countModels(2, {false, false}), 0u);
  // One mobile object and two bases: On_t(A,y) again equals On(A,y); (12) allows at most
  // one On, (14) at most one In (the bases are unrelated), (11) at least one of them:
  // 3 x 3 - 1 = 8.
  EXPECT_EQ(countModels(3, {false, true, true}), 8u);
}

}  // namespace
}  // namespace loci::testing
