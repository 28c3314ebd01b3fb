// The qualitative description: direct relations only, "in" before "on" when both hold.
#include <gtest/gtest.h>

#include "scene/scene_description.h"
#include "tests/support/spatial_axioms_checker.h"

namespace loci {
namespace {

using R = SpatialRelation;
using Texts = std::vector<std::string>;

TEST(SceneDescription, BookInBoxOnTable) {
  // The MAP-like world: the book rests on the box floor and is in the box; the box is on
  // the table; On_t closes transitively.
  RelationValues t(3);
  t.set(R::On, 0, 1);
  t.set(R::In, 0, 1);
  t.set(R::On, 1, 2);
  t.set(R::OnT, 0, 1);
  t.set(R::OnT, 1, 2);
  t.set(R::OnT, 0, 2);
  EXPECT_EQ(describeSceneText({"book", "box", "table"}, t), (Texts{"book in box", "box on table"}));
  DescriptionParams both;
  both.inTakesPrecedence = false;
  EXPECT_EQ(describeSceneText({"book", "box", "table"}, t, both), (Texts{"book in box", "book on box", "box on table"}));
}

TEST(SceneDescription, ImpliedContainmentIsDropped) {
  // A on B in C (the reference's example 2): In(A,C) follows from On_t(A,B), In(B,C).
  RelationValues t(3);
  t.set(R::On, 0, 1);
  t.set(R::OnT, 0, 1);
  t.set(R::In, 1, 2);
  t.set(R::In, 0, 2);
  t.set(R::OnT, 1, 2);
  t.set(R::OnT, 0, 2);
  t.set(R::On, 1, 2);
  EXPECT_EQ(describeSceneText({"A", "B", "C"}, t), (Texts{"A on B", "B in C"}));
  // A in B in C: In(A,C) is implied by (7) as well.
  RelationValues u(3);
  u.set(R::In, 0, 1);
  u.set(R::In, 1, 2);
  u.set(R::In, 0, 2);
  EXPECT_EQ(describeSceneText({"A", "B", "C"}, u), (Texts{"A in B", "B in C"}));
}

TEST(SceneDescription, StackSaysOnlyDirectSupport) {
  RelationValues t(3);
  t.set(R::On, 0, 1);
  t.set(R::On, 1, 2);
  t.set(R::OnT, 0, 1);
  t.set(R::OnT, 1, 2);
  t.set(R::OnT, 0, 2);
  EXPECT_EQ(describeSceneText({"cup", "book", "table"}, t), (Texts{"cup on book", "book on table"}));
}

TEST(SceneDescription, EveryConsistentWorldOfTwoMobilesAndABaseIsDescribedByItsDirectRelations) {
  // Over all worlds satisfying the axioms (checked by the independent checker), each
  // sentence names a true On or In atom, and every true On atom is said unless the
  // same pair is said with "in".
  const std::size_t n = 3;
  std::vector<std::pair<std::size_t, std::size_t>> pairs = {{0, 1}, {0, 2}, {1, 0}, {1, 2}};
  std::size_t consistent = 0;
  for (std::size_t mask = 0; mask < (std::size_t{1} << 12); ++mask) {
    testing::AxiomWorld w(n);
    w.base[2] = true;
    RelationValues t(n);
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const auto [x, y] = pairs[k];
      w.on[x][y] = (mask >> (3 * k)) & 1;
      w.in[x][y] = (mask >> (3 * k + 1)) & 1;
      w.ont[x][y] = (mask >> (3 * k + 2)) & 1;
      t.set(R::On, x, y, w.on[x][y]);
      t.set(R::In, x, y, w.in[x][y]);
      t.set(R::OnT, x, y, w.ont[x][y]);
    }
    if (!testing::satisfiesSpatialAxioms(w)) continue;
    ++consistent;
    const auto sentences = describeScene({"A", "B", "C"}, t);
    for (const auto& s : sentences) EXPECT_TRUE(t.get(s.relation, s.trajector, s.landmark));
    for (const auto& [x, y] : pairs) {
      if (!w.on[x][y]) continue;
      bool said = false;
      for (const auto& s : sentences) said = said || (s.trajector == x && s.landmark == y);
      EXPECT_TRUE(said) << mask;
    }
    EXPECT_FALSE(sentences.empty());  // (11): every mobile object is supported or contained
  }
  EXPECT_GT(consistent, 0u);
}

}  // namespace
}  // namespace loci
