// Scenes belong to rooms (issue 14): a scene's object classes as the map's detections
// (search/scene_detections.h) against the same detections written in the instance
// document, and relation queries (search/relation_query.h) against the probability
// computed directly from the map's presence, the scene reasoner's marginals and the
// knowledge's relation priors: a perceived pair, an unperceived target, two-link chains.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <string>

#include "engine/base/error.h"
#include "scene/scene_reasoner.h"
#include "search/relation_query.h"
#include "search/scene_detections.h"
#include "tests/search/derivation_fixtures.h"

namespace loci {
namespace {

using testing::openBox;
using testing::poseAt;
using testing::searchKnowledge;
using testing::searchMap;
using testing::searchMapJson;

AreaId areaOf(const ConceptualMap& map, PlaceId p) { return *map.state().segmentation().areaOf(p); }

SceneObject object(const std::string& id, const std::string& cls, const GeometrySpec& g, const Eigen::Vector3d& at,
                   bool base = false) {
  SceneObject o;
  o.id = id;
  o.objectClass = cls;
  o.base = base;
  o.geometry = g;
  o.pose = poseAt(at);
  return o;
}

SceneObject table() { return object("table1", "table", GeometrySpec::box({0.8, 0.6, 0.7}), {2.2, 3.0, 0.35}, true); }
SceneObject box() { return object("box1", "box", openBox(0.3, 0.15), {2.2, 3.0, 0.7}); }

// The office (places 4, 5): a table with an open box on it, and a book on the table
// beside the box or (inBox) inside the box.
Scene officeScene(bool withBook, bool inBox = false) {
  Scene s;
  s.objects = {table(), box()};
  if (withBook)
    s.objects.push_back(inBox ? object("book1", "book", GeometrySpec::box({0.2, 0.15, 0.04}), {2.2, 3.0, 0.735})
                              : object("book1", "book", GeometrySpec::box({0.2, 0.15, 0.04}), {2.5, 3.1, 0.72}));
  return s;
}

// P(rel(x, y)) by the scene reasoner, and the sum of x's On and In marginals over the
// objects of `among` (its possible parents in a chain).
struct Marginals {
  std::map<std::tuple<SpatialRelation, std::string, std::string>, double> m;
  double at(SpatialRelation r, const std::string& x, const std::string& y) const {
    const auto it = m.find({r, x, y});
    return it == m.end() ? 0.0 : it->second;
  }
  double sum(const std::string& x, const std::vector<std::string>& among) const {
    double s = 0;
    for (const std::string& y : among) s += at(SpatialRelation::On, x, y) + at(SpatialRelation::In, x, y);
    return s;
  }
};

Marginals sceneMarginals(const Scene& s) {
  const SceneReasoning r = SceneReasoner().run(s);
  Marginals out;
  for (const SceneRelation& x : r.relations) out.m[{x.relation, r.objectIds[x.trajector], r.objectIds[x.landmark]}] = x.marginal;
  return out;
}

// A link's weight when the parents' weights sum above 1 (configuration_prior.h).
double scaled(double w, double sum) { return w / std::max(1.0, sum); }

void expectSameBeliefs(const ConceptualMap& a, const ConceptualMap& b) {
  ASSERT_EQ(a.areas(), b.areas());
  for (AreaId area : a.areas()) {
    const std::vector<double> x = a.categoryBelief(area), y = b.categoryBelief(area);
    for (std::size_t c = 0; c < x.size(); ++c) EXPECT_NEAR(x[c], y[c], 1e-7) << "area" << area;
    for (const char* cls : {"book", "table", "box"}) EXPECT_NEAR(a.presence(area, cls), b.presence(area, cls), 1e-7);
  }
}

TEST(SceneDetections, ChangeTheMapAsTheSameDetectionsWrittenInTheInstanceFile) {
  const KnowledgeBase kb = searchKnowledge();
  auto map = searchMap(kb);
  const std::vector<double> before = map->categoryBelief(areaOf(*map, 4));
  const double tableBefore = map->presence(areaOf(*map, 4), "table");
  const Scene scene = officeScene(true);
  const std::vector<SceneDetections> d = SceneDetections::of(*map, {{"4", scene, "office.json"}});
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].area(), areaOf(*map, 4));
  // The place nearest the objects' mean (x, y), found here by brute force.
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const SceneObject& o : scene.objects) mean += o.pose->position.head<2>() / 3.0;
  PlaceId nearest = 0;
  double best = std::numeric_limits<double>::infinity();
  for (PlaceId p : {4u, 5u}) {
    const Place& pl = map->state().instance().place(p);
    const double dist = std::hypot(pl.x - mean.x(), pl.y - mean.y());
    if (dist < best) best = dist, nearest = p;
  }
  EXPECT_EQ(d[0].place(), nearest);
  ASSERT_EQ(d[0].detections().size(), 3u);  // by class name, one object each
  EXPECT_EQ(d[0].detections()[0].objectClass, "book");
  EXPECT_EQ(d[0].detections()[2].objectClass, "table");
  for (const ObjectDetection& x : d[0].detections()) EXPECT_EQ(x.count, 1u);
  map->applyAll(SceneDetections::updates(d));

  // The independent path: the detections written by hand into the instance document, at
  // the other place of the office (count reports of one area add up wherever they are).
  nlohmann::json doc = searchMapJson();
  doc["detections"] = nlohmann::json::parse(R"([{"place": 5, "class": "book", "count": 1},
      {"place": 5, "class": "box", "count": 1}, {"place": 5, "class": "table", "count": 1}])");
  const auto written = searchMap(kb, doc);
  expectSameBeliefs(*map, *written);
  // And the scene did change the map.
  EXPECT_GT(map->presence(areaOf(*map, 4), "table"), tableBefore + 0.01);
  EXPECT_GT(std::abs(map->categoryBelief(areaOf(*map, 4))[1] - before[1]), 1e-3);
}

TEST(SceneDetections, UnmodelledClassesAndUnclassedObjectsAreNotesAndRoomsAreChecked) {
  const KnowledgeBase kb = searchKnowledge();
  const auto map = searchMap(kb);
  Scene s = officeScene(false);
  s.objects.push_back(object("sofa1", "sofa", GeometrySpec::box({1.5, 0.8, 0.4}), {1.6, 3.2, 0.2}, true));
  s.objects.push_back(object("thing", "", GeometrySpec::box({0.1, 0.1, 0.1}), {2.2, 3.0, 0.75}));
  const SceneDetections d = SceneDetections::of(*map, PerceivedRoom{"area" + std::to_string(areaOf(*map, 5)), s, "s.json"});
  ASSERT_EQ(d.detections().size(), 2u);  // box, table
  ASSERT_EQ(d.notes().size(), 2u);
  EXPECT_NE(d.notes()[0].find("without a class"), std::string::npos) << d.notes()[0];
  EXPECT_NE(d.notes()[1].find("'sofa'"), std::string::npos) << d.notes()[1];
  const auto j = d.toJson();
  EXPECT_EQ(j["detections"][1]["class"], "table");
  EXPECT_EQ(j["notes"].size(), 2u);
  // Unknown rooms, doors and a second scene of one area are refused, naming the scene.
  for (const std::string room : {"area77", "3", "kitchen"}) {
    try {
      SceneDetections::of(*map, PerceivedRoom{room, s, "s.json"});
      ADD_FAILURE() << room;
    } catch (const InvalidArgument& e) {
      EXPECT_NE(std::string(e.what()).find("s.json"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(SceneDetections::of(*map, {{"4", s, "a.json"}, {"5", s, "b.json"}}), InvalidArgument);
}

TEST(RelationQuery, ParsesChainsAndRefusesWhatIsNotOne) {
  const RelationQuery q = RelationQuery::parse("  book IN box on table IN area3 ");
  EXPECT_EQ(q.target(), "book");
  ASSERT_EQ(q.links().size(), 2u);
  EXPECT_EQ(q.links()[0].relation, SpatialRelation::In);
  EXPECT_EQ(q.links()[0].name, "box");
  EXPECT_EQ(q.links()[1].relation, SpatialRelation::On);
  EXPECT_EQ(q.links()[1].name, "table");
  EXPECT_EQ(q.room(), "area3");
  EXPECT_TRUE(RelationQuery::parse("book IN 7").links().empty());
  for (const std::string bad : {"", "book", "book IN", "book ON table", "book NEAR table IN area3",
                                "book ON table ON area3", "ON table IN area3", "book ON IN area3"}) {
    try {
      RelationQuery::parse(bad);
      ADD_FAILURE() << "'" << bad << "' parsed";
    } catch (const InvalidArgument& e) {
      EXPECT_NE(std::string(e.what()).find("expected TARGET (ON|IN NAME)* IN ROOM"), std::string::npos) << e.what();
    }
  }
}

TEST(RelationQuery, PerceivedPairIsPresenceTimesTheSceneMarginal) {
  const KnowledgeBase kb = searchKnowledge();
  auto map = searchMap(kb);
  const Scene scene = officeScene(true);
  const std::vector<PerceivedRoom> scenes{{"4", scene, "office.json"}};
  map->applyAll(SceneDetections::updates(SceneDetections::of(*map, scenes)));
  const Marginals m = sceneMarginals(scene);
  const double on = m.at(SpatialRelation::On, "book1", "table1");
  ASSERT_GT(on, 0.5);  // the book lies on the table
  const double presence = map->presence(areaOf(*map, 4), "book");
  const double expected = presence * scaled(on, m.sum("book1", {"table1", "box1"}));
  for (const std::string text : {"book ON table IN 4", "book1 ON table1 IN 4", "book ON table1 IN 5"}) {
    const RelationAnswer a = RelationQuery::parse(text).probability(*map, scenes);
    EXPECT_NEAR(a.probability, expected, 1e-12) << text;
    EXPECT_EQ(a.targetObject.value_or(""), "book1") << text;
    EXPECT_NEAR(a.presence, presence, 1e-15);
    EXPECT_TRUE(a.perceivedRoom);
  }
  // The book is not on the box: as the scene says.
  EXPECT_NEAR(RelationQuery::parse("book ON box IN 4").probability(*map, scenes).probability,
              presence * scaled(m.at(SpatialRelation::On, "book1", "box1"), m.sum("book1", {"table1", "box1"})), 1e-12);
}

TEST(RelationQuery, TwoLinkChainOfPerceivedObjectsMultipliesTheMarginals) {
  const KnowledgeBase kb = searchKnowledge();
  auto map = searchMap(kb);
  const Scene scene = officeScene(true, true);
  const std::vector<PerceivedRoom> scenes{{"4", scene, "office.json"}};
  map->applyAll(SceneDetections::updates(SceneDetections::of(*map, scenes)));
  const Marginals m = sceneMarginals(scene);
  const double in = m.at(SpatialRelation::In, "book1", "box1"), on = m.at(SpatialRelation::On, "box1", "table1");
  ASSERT_GT(in, 0.2);
  ASSERT_GT(on, 0.5);
  const double expected = map->presence(areaOf(*map, 4), "book") * scaled(in, m.sum("book1", {"table1", "box1"})) *
                          scaled(on, m.sum("box1", {"table1"}));
  EXPECT_NEAR(RelationQuery::parse("book IN box ON table IN 4").probability(*map, scenes).probability, expected, 1e-12);
}

TEST(RelationQuery, UnperceivedTargetUsesTheClassPriorsTimesPresence) {
  const KnowledgeBase kb = searchKnowledge();
  const RelationPriors& pr = kb.knowledge().relations();
  auto map = searchMap(kb);
  const AreaId office = areaOf(*map, 4);
  const double book = map->presence(office, "book"), tbl = map->presence(office, "table"),
               bx = map->presence(office, "box");
  // No scene: one landmark per class the priors list, with the map's presence.
  const double bookSum = pr.on("book", "table") * tbl + pr.in("book", "box") * bx;
  EXPECT_NEAR(RelationQuery::parse("book ON table IN 4").probability(*map, {}).probability,
              book * scaled(pr.on("book", "table") * tbl, bookSum), 1e-12);
  EXPECT_NEAR(RelationQuery::parse("book IN box ON table IN area" + std::to_string(office)).probability(*map, {}).probability,
              book * scaled(pr.in("book", "box") * bx, bookSum) * scaled(pr.on("box", "table") * tbl, pr.on("box", "table") * tbl),
              1e-12);
  EXPECT_NEAR(RelationQuery::parse("book IN 4").probability(*map, {}).probability, book, 1e-12);

  // A scene without the book: the perceived table and box are landmarks (presence 1),
  // the book's links from the priors; the scene's detections move the book's presence.
  const std::vector<PerceivedRoom> scenes{{"4", officeScene(false), "office.json"}};
  map->applyAll(SceneDetections::updates(SceneDetections::of(*map, scenes)));
  const double bookNow = map->presence(office, "book");
  EXPECT_GT(std::abs(bookNow - book), 1e-4);
  const RelationAnswer a = RelationQuery::parse("book ON table IN 4").probability(*map, scenes);
  EXPECT_FALSE(a.targetObject.has_value());
  const Marginals m = sceneMarginals(officeScene(false));
  EXPECT_NEAR(a.probability, bookNow * scaled(pr.on("book", "table"), pr.on("book", "table") + pr.in("book", "box")),
              1e-12);
  EXPECT_NEAR(RelationQuery::parse("book IN box ON table IN 4").probability(*map, scenes).probability,
              bookNow * scaled(pr.in("book", "box"), pr.on("book", "table") + pr.in("book", "box")) *
                  scaled(m.at(SpatialRelation::On, "box1", "table1"), m.sum("box1", {"table1"})),
              1e-12);
}

TEST(RelationQuery, RefusesUnknownRoomsNamesAndAmbiguousTargets) {
  const KnowledgeBase kb = searchKnowledge();
  const auto map = searchMap(kb);
  Scene two = officeScene(true);
  two.objects.push_back(object("book2", "book", GeometrySpec::box({0.2, 0.15, 0.04}), {2.0, 2.9, 0.72}));
  const std::vector<PerceivedRoom> scenes{{"4", two, "two.json"}};
  const auto refused = [&](const std::string& text, const std::string& says) {
    try {
      RelationQuery::parse(text).probability(*map, scenes);
      ADD_FAILURE() << text;
    } catch (const InvalidArgument& e) {
      EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
    }
  };
  refused("book ON table IN area77", "no room 'area77'");
  refused("book ON table IN 4", "book1, book2");
  refused("book1 ON tabel IN 4", "'tabel'");
  refused("teapot ON table IN 1", "no object-class model for 'teapot'");
  EXPECT_GE(RelationQuery::parse("book2 ON table IN 4").probability(*map, scenes).probability, 0.0);
}

}  // namespace
}  // namespace loci
