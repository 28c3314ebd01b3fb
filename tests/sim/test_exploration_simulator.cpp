#include "sim/exploration_simulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <sstream>

#include "engine/base/error.h"
#include "kb/default/knowledge_base.h"
#include "kb/instance/map_state.h"
#include "tests/support/map_demo_inputs.h"

namespace loci {
namespace {


const testing::MapDemoInputs& demo() { return testing::mapDemo(); }

std::string dump(const std::vector<SimulationStep>& steps) {
  std::ostringstream os;
  os.precision(17);
  for (const auto& s : steps)
    for (const auto& u : s.updates) os << s.index << ": " << u << "\n";
  return os.str();
}

TEST(FloorPlan, ShippedPlanIsADemoBuilding) {
  const testing::MapDemoInputs& d = demo();
  EXPECT_GE(d.plan.rooms().size(), 15u);
  std::set<std::string> cats;
  for (const auto& r : d.plan.rooms()) cats.insert(r.category);
  EXPECT_GE(cats.size(), 8u);
  std::set<std::size_t> visitedRooms;
  for (PlaceId p : d.plan.exploration())
    if (const auto r = d.plan.place(p).room) visitedRooms.insert(*r);
  EXPECT_EQ(visitedRooms.size(), d.plan.rooms().size());
}

TEST(FloorPlan, ErrorsNameTheJsonPath) {
  const auto pathOf = [](const std::string& text) {
    try {
      FloorPlan::fromJson(nlohmann::json::parse(text), &demo().kb.knowledge());
    } catch (const DataError& e) {
      return e.path();
    }
    return std::string("(no error)");
  };
  const std::string rooms = R"("rooms": [{"id": "A", "category": "kitchen"}], )";
  EXPECT_EQ(pathOf(R"({"rooms": [{"id": "A", "category": "garage"}], "places": [], "exploration": [1]})"),
            "/rooms/0/category");
  EXPECT_EQ(pathOf("{" + rooms + R"("places": [{"id": 1, "x": 0, "y": 0}], "exploration": [1]})"), "/places/0");
  EXPECT_EQ(pathOf("{" + rooms + R"("places": [{"id": 1, "x": 0, "y": 0, "room": "B"}], "exploration": [1]})"),
            "/places/0/room");
  EXPECT_EQ(pathOf("{" + rooms +
                   R"("places": [{"id": 1, "x": 0, "y": 0, "room": "A"}, {"id": 2, "x": 1, "y": 0, "room": "A"}],
                      "exploration": [1, 2]})"),
            "/exploration/1");
  EXPECT_EQ(pathOf(R"({"rooms": [{"id": "A", "category": "kitchen", "properties": {"shape": "round"}}],
                       "places": [], "exploration": [1]})"),
            "/rooms/0/properties/shape");
}

TEST(ExplorationSimulator, DrawsMissingPropertiesFromTheKnowledge) {
  const testing::MapDemoInputs& d = demo();
  const DefaultKnowledge& k = d.kb.knowledge();
  // One kitchen without properties, given values for the hallway.
  const FloorPlan plan = FloorPlan::fromJson(nlohmann::json::parse(R"({
    "rooms": [{"id": "K", "category": "kitchen"},
              {"id": "H", "category": "hallway", "properties": {"shape": "square"}}],
    "places": [{"id": 1, "x": 0, "y": 0, "room": "K"}, {"id": 2, "x": 1, "y": 0, "room": "H"}],
    "edges": [[1, 2]], "exploration": [1, 2]})"), &k);
  const PropertyModel& size = k.property("size");
  const std::size_t kitchen = k.categoryIndexOrThrow("kitchen");
  std::vector<double> freq(size.numValues(), 0.0);
  const std::size_t n = 4000;
  for (std::uint64_t seed = 1; seed <= n; ++seed) {
    ExplorationSimulatorParams p;
    p.seed = seed;
    const ExplorationSimulator sim(plan, k, d.sensors, p);
    freq[sim.truth()[0].values.at("size")] += 1.0 / n;
    ASSERT_EQ(sim.truth()[1].values.at("shape"), k.property("shape").valueIndexOrThrow("square"));
  }
  for (std::size_t v = 0; v < size.numValues(); ++v) {
    const double q = size.p(v, kitchen);
    EXPECT_NEAR(freq[v], q, 4 * std::sqrt(q * (1 - q) / n)) << size.values()[v];
  }
  EXPECT_EQ(plan.majorityRoom({1, 2, 1}), std::optional<std::size_t>(0));
  EXPECT_EQ(plan.majorityRoom({}), std::nullopt);
  std::ostringstream os;
  plan.print(os);
  EXPECT_NE(os.str().find("K: kitchen, 1 places"), std::string::npos);
}

TEST(ExplorationSimulator, DeterministicPerSeed) {
  const testing::MapDemoInputs& d = demo();
  ExplorationSimulatorParams p;
  p.seed = 42;
  const std::string a = dump(ExplorationSimulator(d.plan, d.kb.knowledge(), d.sensors, p).run());
  const std::string b = dump(ExplorationSimulator(d.plan, d.kb.knowledge(), d.sensors, p).run());
  EXPECT_EQ(a, b);
  p.seed = 43;
  EXPECT_NE(a, dump(ExplorationSimulator(d.plan, d.kb.knowledge(), d.sensors, p).run()));
}

TEST(ExplorationSimulator, StreamSegmentsIntoThePlansRooms) {
  const testing::MapDemoInputs& d = demo();
  for (auto doors : {ExplorationSimulatorParams::DoorReport::OnAddPlace, ExplorationSimulatorParams::DoorReport::MarkDoor}) {
    ExplorationSimulatorParams p;
    p.doorReport = doors;
    MapState m(&d.kb.knowledge());
    std::size_t created = 0, removed = 0, merged = 0;
    for (const auto& s : ExplorationSimulator(d.plan, d.kb.knowledge(), d.sensors, p).run())
      for (const auto& u : s.updates) {
        const MapChange c = m.apply(u);
        created += c.created.size();
        removed += c.removed.size();
        merged += c.merged.size();
      }
    // Places arrive with the edge they were reached by: each room appears once, as one
    // new area, and nothing is merged or dropped on the way.
    EXPECT_EQ(created, d.plan.rooms().size());
    EXPECT_EQ(removed, 0u);
    EXPECT_EQ(merged, 0u);
    const MapSegmentation& seg = m.segmentation();
    ASSERT_EQ(seg.areas().size(), d.plan.rooms().size());
    for (std::size_t r = 0; r < d.plan.rooms().size(); ++r) {
      const auto places = d.plan.placesOf(r);
      const auto area = seg.areaOf(places.front());
      ASSERT_TRUE(area.has_value());
      EXPECT_EQ(seg.area(*area).places, places) << d.plan.rooms()[r].id;
    }
    // Each visited room's every property is observed once per place.
    const AreaId a = *seg.areaOf(d.plan.placesOf(0).front());
    EXPECT_EQ(m.propertyEvidence(a, d.kb.knowledge().property("shape")).factors.size(), d.plan.placesOf(0).size());
  }
}

TEST(ExplorationSimulator, ObservationsFollowTheConfusionMatrices) {
  const testing::MapDemoInputs& d = demo();
  // counts[property][truth][observed]
  std::map<std::string, std::vector<std::vector<double>>> counts;
  for (const auto& m : d.sensors.matrices())
    counts[m.property()].assign(m.values().size(), std::vector<double>(m.values().size(), 0.0));
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    ExplorationSimulatorParams p;
    p.seed = seed;
    p.observationForm = ExplorationSimulatorParams::ObservationForm::Label;
    const ExplorationSimulator sim(d.plan, d.kb.knowledge(), d.sensors, p);
    for (const auto& s : sim.run()) {
      if (!s.room) continue;
      for (const auto& u : s.updates) {
        const auto* o = std::get_if<ObserveProperty>(&u.get());
        if (!o) continue;
        const PropertyModel& pm = d.kb.knowledge().property(o->observation.property);
        const std::size_t truth = sim.truth()[*s.room].values.at(pm.name());
        counts[pm.name()][truth][pm.valueIndexOrThrow(o->observation.label)] += 1;
      }
    }
  }
  for (const auto& m : d.sensors.matrices()) {
    const auto& c = counts[m.property()];
    double correct = 0, total = 0;
    for (std::size_t t = 0; t < c.size(); ++t) {
      double n = 0;
      for (double x : c[t]) n += x;
      correct += c[t][t];
      total += n;
      if (n == 0) continue;
      for (std::size_t o = 0; o < c.size(); ++o) {
        const double q = m.p(o, t), sd = std::sqrt(q * (1 - q) / n);
        EXPECT_NEAR(c[t][o] / n, q, 4 * sd + 1e-3) << m.property() << " " << m.values()[t] << " -> " << m.values()[o];
      }
    }
    // About 85% correct overall, as in the reference.
    EXPECT_NEAR(correct / total, 0.85, 0.04) << m.property();
  }
}

TEST(ExplorationSimulator, ObjectReportsFollowThePoissonAndDetectorModels) {
  const testing::MapDemoInputs& d = demo();
  const DefaultKnowledge& k = d.kb.knowledge();
  const std::size_t seeds = 300;
  double trueTotal = 0, expectTrue = 0, reported = 0, expectReported = 0, var = 0;
  for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
    ExplorationSimulatorParams p;
    p.seed = seed;
    const ExplorationSimulator sim(d.plan, k, d.sensors, p);
    for (const auto& s : sim.run())
      for (const auto& u : s.updates)
        if (const auto* det = std::get_if<DetectObject>(&u.get())) reported += static_cast<double>(det->detection.count);
    for (const auto& t : sim.truth())
      for (std::size_t c = 0; c < k.objectClasses().size(); ++c) {
        const double lambda = k.objectClasses()[c].lambda(t.category);
        const DetectorModel& dm = k.detector(k.objectClasses()[c].name());
        trueTotal += static_cast<double>(t.objectCount[c]);
        expectTrue += lambda;
        expectReported += dm.truePositive * lambda + (1 - dm.trueNegative);
        // Var of Poisson-thinned count plus Bernoulli: tp*lambda + tn*(1-tn).
        var += dm.truePositive * lambda + dm.trueNegative * (1 - dm.trueNegative);
      }
  }
  EXPECT_NEAR(trueTotal, expectTrue, 4 * std::sqrt(expectTrue));
  EXPECT_NEAR(reported, expectReported, 4 * std::sqrt(var));
}

}  // namespace
}  // namespace loci
