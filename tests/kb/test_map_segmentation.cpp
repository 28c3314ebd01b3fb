#include "kb/instance/map_state.h"

#include <gtest/gtest.h>

#include <functional>
#include <limits>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <random>
#include <set>

#include "engine/base/error.h"

namespace loci {
namespace {

InstanceUpdate place(PlaceId id, bool door = false) { return AddPlace{Place{id, double(id), 0.0, door}, std::nullopt}; }
InstanceUpdate edge(PlaceId a, PlaceId b) { return AddEdge{a, b}; }

std::vector<PlaceId> ids(std::initializer_list<PlaceId> l) { return l; }

// Builds a chain 1 - 2 - ... - n of places.
MapState chain(PlaceId n, std::set<PlaceId> doors = {}) {
  MapState m;
  for (PlaceId p = 1; p <= n; ++p) m.apply(place(p, doors.count(p) > 0));
  for (PlaceId p = 1; p < n; ++p) m.apply(edge(p, p + 1));
  return m;
}

TEST(MapSegmentation, DoorSeparatesTwoAreas) {
  const MapState m = chain(5, {3});
  const MapSegmentation& s = m.segmentation();
  ASSERT_EQ(s.areas().size(), 2u);
  EXPECT_EQ(s.areas()[0].places, ids({1, 2}));
  EXPECT_EQ(s.areas()[1].places, ids({4, 5}));
  ASSERT_EQ(s.links().size(), 1u);
  EXPECT_EQ(s.links()[0].doorPlaces, ids({3}));
  EXPECT_EQ(s.neighbours(s.areas()[0].id), std::vector<AreaId>{s.areas()[1].id});
  EXPECT_FALSE(s.areaOf(3).has_value());  // door places belong to no area
}

TEST(MapSegmentation, MarkingADoorSplitsAndUnmarkingMergesBack) {
  MapState m = chain(5);
  ASSERT_EQ(m.segmentation().areas().size(), 1u);
  const AreaId whole = m.segmentation().areas()[0].id;
  const MapChange split = m.apply(MarkDoor{3, true});
  const MapSegmentation& s = m.segmentation();
  ASSERT_EQ(s.areas().size(), 2u);
  // Tie in overlap (2 and 2): the part with the smaller place keeps the id.
  EXPECT_EQ(*s.areaOf(1), whole);
  const AreaId fresh = *s.areaOf(4);
  EXPECT_NE(fresh, whole);
  EXPECT_EQ(s.area(fresh).places, ids({4, 5}));
  ASSERT_EQ(split.split.size(), 1u);
  EXPECT_EQ(split.split[0].from, whole);
  EXPECT_EQ(split.split[0].into, (std::vector<AreaId>{whole, fresh}));
  EXPECT_EQ(split.created, std::vector<AreaId>{fresh});
  EXPECT_TRUE(split.removed.empty());
  EXPECT_EQ(split.placesChanged, std::vector<AreaId>{whole});
  EXPECT_EQ(split.linksAdded, (std::vector<std::pair<AreaId, AreaId>>{{whole, fresh}}));

  const MapChange merge = m.apply(MarkDoor{3, false});
  ASSERT_EQ(m.segmentation().areas().size(), 1u);
  EXPECT_EQ(m.segmentation().areas()[0].id, whole);
  EXPECT_EQ(m.segmentation().areas()[0].places, ids({1, 2, 3, 4, 5}));
  ASSERT_EQ(merge.merged.size(), 1u);
  EXPECT_EQ(merge.merged[0].into, whole);
  EXPECT_EQ(merge.merged[0].from, (std::vector<AreaId>{whole, fresh}));
  EXPECT_EQ(merge.removed, std::vector<AreaId>{fresh});
  EXPECT_EQ(merge.linksRemoved, (std::vector<std::pair<AreaId, AreaId>>{{whole, fresh}}));
  // Fresh ids are never reused.
  m.apply(MarkDoor{2, true});
  EXPECT_NE(*m.segmentation().areaOf(3), fresh);
}

TEST(MapSegmentation, LargerPartKeepsTheIdAndOthersAreUntouched) {
  // 1-2-3-4-5-6 | door 7 | 8-9: marking 2 a door leaves {1} and {3..6}.
  MapState m = chain(9, {7});
  const AreaId left = *m.segmentation().areaOf(1), right = *m.segmentation().areaOf(8);
  const MapChange c = m.apply(MarkDoor{2, true});
  EXPECT_EQ(*m.segmentation().areaOf(3), left);
  EXPECT_NE(*m.segmentation().areaOf(1), left);
  EXPECT_EQ(*m.segmentation().areaOf(8), right);
  EXPECT_EQ(c.created, std::vector<AreaId>{*m.segmentation().areaOf(1)});
  EXPECT_TRUE(std::find(c.placesChanged.begin(), c.placesChanged.end(), right) == c.placesChanged.end());
  // Removing the cut place 5 splits {3..6}; removing the door 7 drops the link.
  const MapChange r = m.apply(RemovePlace{5});
  ASSERT_EQ(r.split.size(), 1u);
  EXPECT_EQ(r.split[0].from, left);
  const MapChange d = m.apply(RemovePlace{7});
  EXPECT_EQ(d.linksRemoved.size(), 1u);
  EXPECT_TRUE(m.segmentation().neighbours(right).empty());
}

TEST(MapSegmentation, DoorClustersAndInnerDoors) {
  // Two door places in a row link the areas on both sides.
  MapState m = chain(6, {3, 4});
  ASSERT_EQ(m.segmentation().links().size(), 1u);
  EXPECT_EQ(m.segmentation().links()[0].doorPlaces, ids({3, 4}));
  // A door place whose neighbours are all in one area links nothing.
  MapState n = chain(3, {2});
  n.apply(place(4));
  n.apply(edge(1, 4));
  n.apply(edge(4, 3));
  EXPECT_EQ(n.segmentation().areas().size(), 1u);
  EXPECT_TRUE(n.segmentation().links().empty());
  // A door place between three areas links all three pairs.
  MapState t;
  for (PlaceId p = 1; p <= 4; ++p) t.apply(place(p, p == 4));
  for (PlaceId p = 1; p <= 3; ++p) t.apply(edge(p, 4));
  EXPECT_EQ(t.segmentation().links().size(), 3u);
}

// Partition of the non-door places by an independent union-find over the edges.
std::set<std::set<PlaceId>> unionFindAreas(const InstanceKnowledge& k) {
  std::map<PlaceId, PlaceId> parent;
  const std::function<PlaceId(PlaceId)> find = [&](PlaceId x) { return parent[x] == x ? x : parent[x] = find(parent[x]); };
  for (const Place& p : k.places())
    if (!p.door) parent[p.id] = p.id;
  for (const auto& [a, b] : k.edges())
    if (parent.count(a) && parent.count(b)) parent[find(a)] = find(b);
  std::map<PlaceId, std::set<PlaceId>> groups;
  for (const auto& [p, q] : parent) groups[find(p)].insert(p);
  std::set<std::set<PlaceId>> out;
  for (const auto& [r, g] : groups) out.insert(g);
  return out;
}

TEST(MapSegmentation, RandomUpdatesAgreeWithUnionFindAndKeepUntouchedIds) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    std::mt19937_64 rng(seed);
    MapState m;
    PlaceId next = 1;
    for (int step = 0; step < 150; ++step) {
      const MapSegmentation before = m.segmentation();
      const auto placesNow = m.instance().places();
      const int kind = static_cast<int>(rng() % 10);
      std::set<PlaceId> touched;
      if (placesNow.size() < 3 || kind < 3) {
        const PlaceId id = next++;
        m.apply(AddPlace{Place{id, 0, 0, rng() % 5 == 0}, std::nullopt});
        if (!placesNow.empty()) {
          const PlaceId other = placesNow[rng() % placesNow.size()].id;
          m.apply(edge(id, other));
          touched = {id, other};
        }
      } else {
        const PlaceId a = placesNow[rng() % placesNow.size()].id, b = placesNow[rng() % placesNow.size()].id;
        if (kind < 6 && a != b) m.apply(edge(a, b));
        else if (kind < 7) m.apply(RemoveEdge{a, b});
        else if (kind < 9) m.apply(MarkDoor{a, !m.instance().place(a).door});
        else m.apply(RemovePlace{a});
        touched = {a, b};
      }
      const MapSegmentation& s = m.segmentation();
      std::set<std::set<PlaceId>> got;
      for (const auto& a : s.areas()) got.insert({a.places.begin(), a.places.end()});
      ASSERT_EQ(got, unionFindAreas(m.instance())) << "seed " << seed << " step " << step;
      // Areas whose places did not change keep their ids.
      for (const auto& a : before.areas()) {
        const auto now = s.areaOf(a.places.front());
        if (now && s.area(*now).places == a.places) {
          EXPECT_EQ(*now, a.id) << "seed " << seed;
        }
      }
      // Links: areas joined through a door cluster, checked pairwise by brute force.
      for (const auto& l : s.links()) {
        bool ok = false;
        for (PlaceId d : l.doorPlaces)
          for (PlaceId n : m.instance().neighbours(d)) ok = ok || s.areaOf(n) == l.a || s.areaOf(n) == l.b;
        EXPECT_TRUE(ok);
      }
    }
  }
}

// The incremental fast path and the local re-segmentation (doors marked and unmarked,
// edges and places added and removed) give exactly what re-segmenting every time gives.
TEST(MapState, IncrementalEqualsFullResegmentation) {
  MapStateParams full;
  full.resegmentation = MapStateParams::Resegmentation::Full;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    std::mt19937_64 rng(seed);
    MapState fast, slow(nullptr, full);
    PlaceId next = 1;
    std::vector<PlaceId> known;
    for (int step = 0; step < 200; ++step) {
      const int kind = static_cast<int>(rng() % 10);
      std::optional<InstanceUpdate> u;
      if (known.empty() || kind < 5) {
        std::optional<PlaceId> from;
        if (!known.empty() && rng() % 6 != 0) from = known[rng() % known.size()];
        u = AddPlace{Place{next, 0, 0, rng() % 5 == 0}, from};
        known.push_back(next++);
      } else {
        const std::size_t ia = rng() % known.size();
        const PlaceId a = known[ia], b = known[rng() % known.size()];
        if (a == b) continue;
        const std::set<PlaceId>& around = fast.instance().neighbours(a);
        if (kind < 7) u = AddEdge{a, b};
        else if (kind < 9) u = MarkDoor{a, !fast.instance().place(a).door};
        else if (!around.empty() && rng() % 2 == 0) u = RemoveEdge{a, *around.begin()};
        else {
          u = RemovePlace{a};
          known.erase(known.begin() + static_cast<std::ptrdiff_t>(ia));
        }
      }
      const MapChange cf = fast.apply(*u), cs = slow.apply(*u);
      ASSERT_TRUE(fast.segmentation().equals(slow.segmentation()))
          << "seed " << seed << " step " << step << ": " << *u << "\n" << fast.segmentation() << "vs\n" << slow.segmentation();
      ASSERT_TRUE(cf.equals(cs)) << "seed " << seed << " step " << step << ": " << *u << "\n" << cf << "vs\n" << cs;
    }
  }
}

TEST(MapState, PropertyEvidenceAccumulatesOverTheAreasPlaces) {
  const PropertyModel shape("shape", {"elongated", "square"}, {{0.8, 0.2}, {0.3, 0.7}});
  MapState m = chain(5, {3});
  const auto obs = [](PlaceId p, const std::string& label, double c) {
    PropertyObservation o;
    o.place = p;
    o.property = "shape";
    o.label = label;
    o.confidence = c;
    return InstanceUpdate(ObserveProperty{o});
  };
  const MapChange c1 = m.apply(obs(1, "square", 0.9));
  EXPECT_EQ(c1.evidenceChanged, std::vector<AreaId>{*m.segmentation().areaOf(1)});
  m.apply(obs(2, "square", 0.6));
  m.apply(obs(3, "elongated", 0.99));  // at the door: no area
  PropertyObservation dist;
  dist.place = 4;
  dist.property = "shape";
  dist.form = PropertyObservation::Form::Distribution;
  dist.distribution = {{"square", 0.25}, {"elongated", 0.75}};
  m.apply(ObserveProperty{dist});
  const AreaId left = *m.segmentation().areaOf(1), right = *m.segmentation().areaOf(4);
  const auto el = m.propertyEvidence(left, shape);
  ASSERT_EQ(el.factors.size(), 2u);
  const auto ll = el.logLikelihood(2);
  EXPECT_NEAR(ll[1], std::log(0.9 * 0.6), 1e-12);
  EXPECT_NEAR(ll[0], std::log(0.1 * 0.4), 1e-12);
  const auto er = m.propertyEvidence(right, shape);
  ASSERT_EQ(er.factors.size(), 1u);
  EXPECT_NEAR(er.factors[0].likelihood[0], 0.75, 1e-12);
  // Unmarking the door merges the areas: all four observations now count for one area.
  m.apply(MarkDoor{3, false});
  const auto all = m.propertyEvidence(*m.segmentation().areaOf(1), shape).logLikelihood(2);
  EXPECT_NEAR(all[1], std::log(0.9 * 0.6 * 0.01 * 0.25), 1e-12);
}

TEST(MapState, ObjectEvidenceSumsCountsAndChecksKnowledge) {
  MapState m = chain(3);
  const auto det = [](PlaceId p, std::size_t n) {
    ObjectDetection d;
    d.place = p;
    d.objectClass = "computer";
    d.count = n;
    return InstanceUpdate(DetectObject{d});
  };
  m.apply(det(1, 1));
  m.apply(det(3, 1));
  ObjectDetection yes;
  yes.place = 2;
  yes.objectClass = "computer";
  yes.form = ObjectDetection::Form::Presence;
  yes.present = true;
  m.apply(DetectObject{yes});
  const AreaId a = m.segmentation().areas()[0].id;
  const AreaObjectEvidence e = m.objectEvidence(a, "computer");
  EXPECT_EQ(e.totalCount, 2u);
  EXPECT_EQ(e.countReports, 2u);
  ASSERT_EQ(e.presenceReports.size(), 1u);
  const DetectorModel d{0.8, 0.7};
  const auto l = e.logLikelihood(d, 4);
  EXPECT_EQ(l[0], -std::numeric_limits<double>::infinity());  // two reports need at least one object
  for (std::size_t n = 1; n <= 4; ++n)
    EXPECT_NEAR(l[n], std::log(d.countProbability(2, n) * d.presenceLikelihood(true, 4)[n]), 1e-12);
  EXPECT_TRUE(m.objectEvidence(a, "robot").empty());
  EXPECT_EQ(m.detectedClasses(a), std::vector<std::string>{"computer"});

  // With knowledge attached, unknown classes and property values are refused.
  const PropertyModel shape("shape", {"elongated", "square"}, {{0.5, 0.5}});
  const DefaultKnowledge k({"room"}, {1.0}, 1.0, {shape}, {ObjectClassModel("cup", {ExpectedCount::fromPresence(0.5)})},
                           DetectorModel{}, {});
  MapState checked(&k);
  checked.apply(place(1));
  EXPECT_THROW(checked.apply(det(1, 1)), InvalidArgument);
  PropertyObservation bad;
  bad.place = 1;
  bad.property = "shape";
  bad.label = "round";
  EXPECT_THROW(checked.apply(ObserveProperty{bad}), InvalidArgument);
  EXPECT_TRUE(checked.instance().observations().empty());
  EXPECT_THROW(checked.apply(edge(1, 9)), InvalidArgument);
}

TEST(MapState, ApplyAllReportsTheCombinedChange) {
  MapState m = chain(5);
  const AreaId whole = m.segmentation().areas()[0].id;
  const MapChange c = m.applyAll({MarkDoor{3, true}, place(6), edge(5, 6)});
  ASSERT_EQ(c.split.size(), 1u);
  EXPECT_EQ(c.split[0].from, whole);
  EXPECT_EQ(c.created.size(), 1u);
  EXPECT_EQ(m.segmentation().area(c.created[0]).places, ids({4, 5, 6}));
}

}  // namespace
}  // namespace loci
