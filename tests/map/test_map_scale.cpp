// The conceptual map at building scale (sim/grid_building.h): after a seeded random
// sequence of every update kind on a 300-room grid, the incremental map (local warm
// starts of residual BP) equals a fresh map that applies the same final state as one
// batch and runs BP cold (an independent path: one segmentation, every area summed out,
// no kept messages), within the BP tolerance.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/base/seeded_random.h"
#include "map/conceptual_map.h"
#include "sim/grid_building.h"
#include "tests/map/map_fixtures.h"

namespace loci {
namespace {

using namespace maptest;

GridBuilding gridOf(const DefaultKnowledge& k, std::size_t rooms) {
  GridBuildingParams gp;
  gp.rooms = rooms;
  return GridBuilding::make(k, gp);
}

TEST(ConceptualMapScale, IncrementalEqualsAFreshBatchAfterRandomUpdates) {
  const KnowledgeBase kb = siteKb();
  const DefaultKnowledge& k = kb.knowledge();
  const GridBuilding g = gridOf(k, 300);
  ConceptualMapParams mp;
  mp.bp.tolerance = 1e-12;
  mp.inPlaceMinAreas = 0;  // the in-place paths, which a map this small does not take by default
  ConceptualMap m(k, mp);
  std::vector<InstanceUpdate> all = g.updates;
  m.applyAll(g.updates);
  SeededRandom rng(21);
  PlaceId id = g.nextId;
  const auto& apps = k.property("appearance").values();
  std::size_t evidence = 0, structural = 0;
  auto apply = [&](const InstanceUpdate& u) {
    all.push_back(u);
    const UpdateReport r = m.apply(u);
    ASSERT_TRUE(r.converged);
    evidence += r.kind == UpdateReport::Kind::Evidence;
    structural += r.kind == UpdateReport::Kind::Structural;
  };
  for (int step = 0; step < 40; ++step) {
    const PlaceId room = g.firstPlace[rng.index(g.firstPlace.size())];
    switch (step % 5) {
      case 0: apply(label(room + 1, "appearance", apps[rng.index(apps.size())], 0.6)); break;
      case 1: apply(count(room, k.objectClasses().back().name(), rng.index(3))); break;
      case 2: apply(placeFrom(id++, room)); break;
      case 3: apply(MarkDoor{room + 1, step % 10 == 3}); break;  // splits a room; unmarking merges
      default: {
        const PlaceId d = id++;
        apply(placeFrom(d, room, true));
        apply(placeFrom(id++, d));  // a new room behind a new door
      }
    }
  }
  EXPECT_GT(evidence, 0u);
  EXPECT_GT(structural, 0u);
  ConceptualMap fresh(k, mp);
  fresh.applyAll(all);
  // Area ids follow the history (a split keeps the old id on one part), so the areas
  // are matched by their places.
  ASSERT_EQ(m.areas().size(), fresh.areas().size());
  for (AreaId a : m.areas()) {
    const std::vector<PlaceId>& places = m.state().segmentation().area(a).places;
    const auto b = fresh.state().segmentation().areaOf(places.front());
    ASSERT_TRUE(b.has_value());
    ASSERT_EQ(places, fresh.state().segmentation().area(*b).places) << "area " << a;
    const std::vector<double> x = m.categoryBelief(a), y = fresh.categoryBelief(*b);
    for (std::size_t c = 0; c < x.size(); ++c) ASSERT_NEAR(x[c], y[c], 1e-9) << "area " << a;
    for (const auto& o : k.objectClasses()) {
      const std::vector<double> cx = m.countBelief(a, o.name()), cy = fresh.countBelief(*b, o.name());
      for (std::size_t n = 0; n < cx.size(); ++n) ASSERT_NEAR(cx[n], cy[n], 1e-9);
    }
  }
  ASSERT_NEAR(*m.result().logZ, *fresh.result().logZ, 1e-7);
}

// Each structural kind made local (a door mark splitting a room, its unmarking merging
// it back, a new room behind a new door, the room and the door removed) is edited in
// place and equals a map that rebuilds its category graph at every structural update,
// and one that compacts (rebuilds) as soon as a dead factor is left.
TEST(ConceptualMapScale, StructuralUpdatesInPlaceEqualRebuilds) {
  const KnowledgeBase kb = siteKb();
  const DefaultKnowledge& k = kb.knowledge();
  const GridBuilding g = gridOf(k, 30);
  ConceptualMapParams local, rebuilt, compacted;
  for (ConceptualMapParams* p : {&local, &rebuilt, &compacted}) p->bp.tolerance = 1e-12, p->inPlaceMinAreas = 0;
  rebuilt.inPlaceStructure = false;
  compacted.compactDeadShare = 0.0;
  ConceptualMap a(k, local), b(k, rebuilt), c(k, compacted);
  for (ConceptualMap* m : {&a, &b, &c}) m->applyAll(g.updates);
  SeededRandom rng(4);
  PlaceId id = g.nextId;
  std::size_t compactions = 0;
  for (int round = 0; round < 6; ++round) {
    const PlaceId room = g.firstPlace[rng.index(g.firstPlace.size())];
    const PlaceId door = id++, behind = id++;
    const std::vector<InstanceUpdate> steps = {MarkDoor{room + 1, true}, MarkDoor{room + 1, false},
                                               placeFrom(door, room + 2, true), placeFrom(behind, door),
                                               RemovePlace{behind}, RemovePlace{door}};
    for (std::size_t s = 0; s < steps.size(); ++s) {
      if (s == 2 || s == 5) {  // a door alone links nothing: no structural change
        for (ConceptualMap* m : {&a, &b, &c}) m->apply(steps[s]);
        continue;
      }
      const UpdateReport ra = a.apply(steps[s]), rb = b.apply(steps[s]), rc = c.apply(steps[s]);
      ASSERT_EQ(ra.kind, UpdateReport::Kind::Structural) << steps[s];
      EXPECT_TRUE(ra.inPlace) << steps[s];
      EXPECT_FALSE(rb.inPlace);
      compactions += !rc.inPlace;
      ASSERT_TRUE(ra.converged && rb.converged && rc.converged);
      ASSERT_EQ(a.areas(), b.areas());
      ASSERT_EQ(a.areas(), c.areas());
      for (AreaId x : a.areas()) {
        const std::vector<double> pa = a.categoryBelief(x), pb = b.categoryBelief(x), pc = c.categoryBelief(x);
        for (std::size_t i = 0; i < pa.size(); ++i) {
          ASSERT_NEAR(pa[i], pb[i], 1e-9) << steps[s] << " area " << x;
          ASSERT_NEAR(pa[i], pc[i], 1e-9) << steps[s] << " area " << x;
        }
      }
      ASSERT_NEAR(*a.result().logZ, *b.result().logZ, 1e-7) << steps[s];
      ASSERT_NEAR(*a.result().logZ, *c.result().logZ, 1e-7) << steps[s];
    }
  }
  // The in-place map left dead variables behind (merged and removed areas); the
  // compacting one rebuilt.
  EXPECT_GT(a.categoryGraph().deadVariables(), 0u);
  EXPECT_GT(compactions, 0u);
}

// Below ConceptualMapParams::inPlaceMinAreas a structural update rebuilds (cheaper on
// small maps); from it on, the same update is edited in place.
TEST(ConceptualMapScale, SmallMapsRebuildLargeOnesEditInPlace) {
  const KnowledgeBase kb = siteKb();
  const DefaultKnowledge& k = kb.knowledge();
  const GridBuilding g = gridOf(k, 30);
  ConceptualMapParams small, large;
  small.inPlaceMinAreas = 1000;
  large.inPlaceMinAreas = 10;
  ConceptualMap a(k, small), b(k, large);
  a.applyAll(g.updates);
  b.applyAll(g.updates);
  ASSERT_GE(a.areas().size(), 10u);
  const InstanceUpdate split = MarkDoor{g.firstPlace[3] + 1, true};
  const UpdateReport ra = a.apply(split), rb = b.apply(split);
  EXPECT_EQ(ra.kind, UpdateReport::Kind::Structural);
  EXPECT_FALSE(ra.inPlace);
  EXPECT_TRUE(rb.inPlace);
}

}  // namespace
}  // namespace loci
