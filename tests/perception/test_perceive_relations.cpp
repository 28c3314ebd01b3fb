// perceiveRelations on the shipped example scenes: which pairs get a value, from which
// source, and that the geometric values pick out the intended relations.
#include <gtest/gtest.h>

#include <filesystem>
#include <cmath>
#include <map>
#include <random>

#include "geometry/world_shape.h"
#include "perception/perceive_relations.h"
#include "perception/perception_json.h"

namespace loci {
namespace {

Scene example(const std::string& name) {
  return loadPerceptionFile((std::filesystem::path(LOCI_SOURCE_DIR) / "examples" / "scenes" / name).string());
}

// "On(book,box)" -> perceived relation
std::map<std::string, PerceivedRelation> byName(const Scene& s, const std::vector<PerceivedRelation>& rs) {
  std::map<std::string, PerceivedRelation> m;
  for (const auto& r : rs)
    m[relationName(r.relation) + "(" + s.objects[r.trajector].id + "," + s.objects[r.landmark].id + ")"] = r;
  return m;
}

TEST(PerceiveRelations, EveryOrderedPairWithNonBaseTrajector) {
  const Scene s = example("book_in_box_on_table.json");
  const auto rs = perceiveRelations(s);
  // 2 non-base objects x 2 landmarks x {On, In}
  ASSERT_EQ(rs.size(), 8u);
  for (const auto& r : rs) {
    EXPECT_NE(r.trajector, r.landmark);
    EXPECT_FALSE(s.objects[r.trajector].base);
    EXPECT_EQ(r.source, PerceptionSource::Geometry);
    ASSERT_TRUE(r.p.has_value());
    EXPECT_GE(*r.p, 0.0);
    EXPECT_LE(*r.p, 1.0);
  }
}

TEST(PerceiveRelations, BookInBoxOnTable) {
  const Scene s = example("book_in_box_on_table.json");
  const auto m = byName(s, perceiveRelations(s));
  EXPECT_GT(*m.at("In(book,box)").p, 0.95);
  EXPECT_GT(*m.at("On(book,box)").p, 0.95);  // resting on the floor plate
  EXPECT_GT(*m.at("On(box,table)").p, 0.95);
  EXPECT_LT(*m.at("In(box,table)").p, 0.05);
  EXPECT_LT(*m.at("In(book,table)").p, 0.05);
  EXPECT_LT(*m.at("On(book,table)").p, 0.2);  // 1 cm above it: the box floor is between
  EXPECT_LT(*m.at("On(box,book)").p, 0.05);
  EXPECT_LT(*m.at("In(box,book)").p, 0.05);
}

TEST(PerceiveRelations, BallInBowlAndMugAndStack) {
  {
    const Scene s = example("ball_in_bowl.json");
    const auto m = byName(s, perceiveRelations(s));
    EXPECT_GT(*m.at("In(ball,bowl)").p, 0.95);
    EXPECT_GT(*m.at("On(bowl,table)").p, 0.95);
    EXPECT_LT(*m.at("In(bowl,ball)").p, 0.05);
  }
  {
    const Scene s = example("mug_on_table.json");
    const auto m = byName(s, perceiveRelations(s));
    EXPECT_GT(*m.at("On(mug,table)").p, 0.95);
    EXPECT_LT(*m.at("In(mug,table)").p, 0.05);
  }
  {
    const Scene s = example("stack_on_table.json");
    const auto m = byName(s, perceiveRelations(s));
    EXPECT_GT(*m.at("On(cup,book)").p, 0.95);
    EXPECT_GT(*m.at("On(book,table)").p, 0.95);
    EXPECT_LT(*m.at("On(cup,table)").p, 0.05);
  }
  {
    const Scene s = example("beside_box.json");
    const auto m = byName(s, perceiveRelations(s));
    EXPECT_LT(*m.at("In(cube,box)").p, 0.05);
    EXPECT_GT(*m.at("On(cube,table)").p, 0.95);
  }
}

TEST(PerceiveRelations, ObservationsOverrideAndMissingGeometryGivesNone) {
  const Scene s = example("mixed.json");
  const auto rs = perceiveRelations(s);
  ASSERT_EQ(rs.size(), 8u);  // book and keys, each against 2 landmarks, On and In
  const auto m = byName(s, rs);
  EXPECT_EQ(m.at("On(keys,table)").source, PerceptionSource::Observation);
  EXPECT_DOUBLE_EQ(*m.at("On(keys,table)").p, 0.8);
  EXPECT_EQ(m.at("In(keys,table)").source, PerceptionSource::None);
  EXPECT_FALSE(m.at("In(keys,table)").p.has_value());
  EXPECT_EQ(m.at("On(book,keys)").source, PerceptionSource::None);
  EXPECT_EQ(m.at("On(book,table)").source, PerceptionSource::Geometry);
}

TEST(PerceiveRelations, ObservationBeatsGeometry) {
  Scene s = example("stack_on_table.json");
  s.observations.push_back(Observation{SpatialRelation::On, 0, 1, 0.25});  // On(cup, book)
  const auto m = byName(s, perceiveRelations(s));
  EXPECT_EQ(m.at("On(cup,book)").source, PerceptionSource::Observation);
  EXPECT_DOUBLE_EQ(*m.at("On(cup,book)").p, 0.25);
}

TEST(PerceiveRelations, EqualsTheModelsEvaluatedDirectlyIncludingFarPairs) {
  Scene s = example("stack_on_table.json");
  SceneObject far = s.objects[1];  // a second book, 2 m away on the floor
  far.id = "far_book";
  far.pose->position = {2.0, 0.0, 0.015};
  s.objects.push_back(far);
  const OnModel on;
  const InModel in;
  std::size_t checked = 0;
  for (const auto& r : perceiveRelations(s)) {
    const WorldShape a = WorldShape::place(*s.objects[r.trajector].geometry, *s.objects[r.trajector].pose);
    const WorldShape b = WorldShape::place(*s.objects[r.landmark].geometry, *s.objects[r.landmark].pose);
    const double direct = r.relation == SpatialRelation::On ? on.value(a, b) : in.value(a, b);
    EXPECT_NEAR(*r.p, direct, 1e-12);
    ++checked;
  }
  EXPECT_EQ(checked, 3u * 3u * 2u);
}

}  // namespace
}  // namespace loci

namespace loci {
namespace {

// Seeded random clutter: boxes, balls and open boxes at random poses around a table,
// overlapping or not. Every perceived value must be finite and in [0, 1].
TEST(PerceiveRelations, RandomClutterGivesValuesInTheUnitInterval) {
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::size_t values = 0;
  for (int sceneIndex = 0; sceneIndex < 12; ++sceneIndex) {
    Scene s;
    SceneObject table;
    table.id = "table";
    table.base = true;
    table.geometry = GeometrySpec::box({1.0, 1.0, 0.05});
    table.pose = Pose{};
    s.objects.push_back(table);
    for (int k = 0; k < 4; ++k) {
      SceneObject o;
      o.id = "o" + std::to_string(k);
      const int kind = (sceneIndex + k) % 3;
      if (kind == 0) o.geometry = GeometrySpec::box({0.1 + 0.05 * u(rng), 0.1 + 0.05 * u(rng), 0.1 + 0.05 * u(rng)});
      if (kind == 1) {
        std::vector<Eigen::Vector3d> v;
        for (int i = 0; i < 14; ++i) v.push_back(0.06 * Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized());
        o.geometry = GeometrySpec::convex(v);
      }
      if (kind == 2) {
        const double t = 0.01;
        o.geometry = GeometrySpec::compound({boxCorners({0.2, 0.2, t}, {0, 0, t / 2}),
                                             boxCorners({t, 0.2, 0.1}, {0.095, 0, 0.06}),
                                             boxCorners({t, 0.2, 0.1}, {-0.095, 0, 0.06})});
      }
      Pose p;
      p.position = {0.2 * u(rng), 0.2 * u(rng), 0.03 + 0.1 * std::abs(u(rng))};
      p.orientation = Eigen::Quaterniond(1.0 + u(rng), 0.3 * u(rng), 0.3 * u(rng), u(rng)).normalized();
      o.pose = p;
      s.objects.push_back(o);
    }
    for (const auto& r : perceiveRelations(s)) {
      ASSERT_TRUE(r.p.has_value());
      EXPECT_TRUE(std::isfinite(*r.p));
      EXPECT_GE(*r.p, 0.0);
      EXPECT_LE(*r.p, 1.0);
      ++values;
    }
  }
  EXPECT_EQ(values, 12u * 4u * 4u * 2u);
}

}  // namespace
}  // namespace loci
