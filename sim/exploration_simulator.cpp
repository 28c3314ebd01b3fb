#include "sim/exploration_simulator.h"

#include <set>

#include "engine/base/error.h"
#include "engine/base/seeded_random.h"

namespace loci {

namespace {
// The walk's random stream is apart from the ground truth's, so that changing, e.g., the
// observation form does not change the building.
constexpr std::uint64_t kWalkStream = 0x5EED0F0B5E77A710ull;
}  // namespace

ExplorationSimulator::ExplorationSimulator(const FloorPlan& plan, const DefaultKnowledge& knowledge,
                                           const SensorModel& sensors, ExplorationSimulatorParams params)
    : plan_(plan), knowledge_(knowledge), sensors_(sensors), params_(std::move(params)) {
  for (const auto& m : sensors_.matrices()) {
    const PropertyModel* pm = knowledge_.findProperty(m.property());
    LOCI_REQUIRE(pm, "the sensors observe '" + m.property() + "', which the knowledge lacks");
    LOCI_REQUIRE(pm->values() == m.values(), "sensor and knowledge values of '" + m.property() + "' differ");
  }
  SeededRandom rng(params_.seed);
  const auto& classes = knowledge_.objectClasses();
  for (std::size_t r = 0; r < plan_.rooms().size(); ++r) {
    const PlanRoom& room = plan_.rooms()[r];
    RoomTruth t;
    t.room = room.id;
    t.category = knowledge_.categoryIndexOrThrow(room.category);
    for (const auto& pm : knowledge_.properties()) {
      const auto given = room.properties.find(pm.name());
      t.values[pm.name()] =
          given != room.properties.end() ? pm.valueIndexOrThrow(given->second) : rng.categorical(pm.given(t.category));
    }
    const std::vector<PlaceId> places = plan_.placesOf(r);
    t.objectCount.assign(classes.size(), 0);
    t.spuriousAt.assign(classes.size(), std::nullopt);
    for (std::size_t c = 0; c < classes.size(); ++c) {
      const std::size_t n = rng.poisson(classes[c].lambda(t.category));
      const DetectorModel& d = knowledge_.detector(classes[c].name(), params_.detectorContext);
      const bool spurious = rng.bernoulli(1 - d.trueNegative);
      if (places.empty()) continue;  // a room never entered holds nothing observable
      t.objectCount[c] = n;
      for (std::size_t i = 0; i < n; ++i) {
        auto& at = t.objectsAt[places[rng.index(places.size())]];
        at.resize(classes.size(), 0);
        ++at[c];
      }
      if (spurious) t.spuriousAt[c] = places[rng.index(places.size())];
    }
    truth_.push_back(std::move(t));
  }
}

std::vector<SimulationStep> ExplorationSimulator::run() const {
  SeededRandom rng(params_.seed ^ kWalkStream);
  const auto& classes = knowledge_.objectClasses();
  std::vector<SimulationStep> steps;
  std::set<PlaceId> visited;
  std::set<std::pair<PlaceId, PlaceId>> travelled;
  std::set<std::size_t> roomsEntered;
  std::optional<PlaceId> previous;
  for (std::size_t i = 0; i < plan_.exploration().size(); ++i) {
    const PlaceId p = plan_.exploration()[i];
    const PlanPlace& pl = plan_.place(p);
    SimulationStep s;
    s.index = i;
    s.place = p;
    s.room = pl.room;
    const bool first = visited.insert(p).second;
    if (previous) {
      const auto e = std::make_pair(std::min(*previous, p), std::max(*previous, p));
      const bool newEdge = travelled.insert(e).second;
      if (newEdge && !first) s.updates.emplace_back(AddEdge{*previous, p});
    }
    if (first) {
      const bool doorNow = pl.door && params_.doorReport == ExplorationSimulatorParams::DoorReport::OnAddPlace;
      s.updates.emplace_back(AddPlace{Place{p, pl.x, pl.y, doorNow}, previous});
    }
    if (first && pl.door && params_.doorReport == ExplorationSimulatorParams::DoorReport::MarkDoor)
      s.updates.emplace_back(MarkDoor{p, true});
    if (first && pl.room) {
      const RoomTruth& t = truth_[*pl.room];
      for (const auto& m : sensors_.matrices()) {
        const std::size_t truthValue = t.values.at(m.property());
        const std::size_t o = rng.categorical(m.rows()[truthValue]);
        s.observedValues[m.property()] = o;
        PropertyObservation ob;
        ob.place = p;
        ob.property = m.property();
        if (params_.observationForm == ExplorationSimulatorParams::ObservationForm::Likelihood) {
          ob.form = PropertyObservation::Form::Distribution;
          const auto l = m.likelihoodOf(o);
          for (std::size_t v = 0; v < l.size(); ++v) ob.distribution.emplace_back(m.values()[v], l[v]);
        } else {
          ob.form = PropertyObservation::Form::Label;
          ob.label = m.values()[o];
          ob.confidence = m.confidenceOf(o);
        }
        s.updates.emplace_back(ObserveProperty{ob});
      }
      const bool firstInRoom = roomsEntered.insert(*pl.room).second;
      const auto here = t.objectsAt.find(p);
      for (std::size_t c = 0; c < classes.size(); ++c) {
        const DetectorModel& d = knowledge_.detector(classes[c].name(), params_.detectorContext);
        std::size_t k = 0;
        const std::size_t n = here == t.objectsAt.end() ? 0 : here->second[c];
        for (std::size_t j = 0; j < n; ++j) k += rng.bernoulli(d.truePositive) ? 1 : 0;
        if (t.spuriousAt[c] == p) ++k;
        using Z = ExplorationSimulatorParams::ZeroReports;
        const bool report = k > 0 || params_.zeroReports == Z::EveryPlace ||
                            (params_.zeroReports == Z::FirstPlaceOfRoom && firstInRoom);
        if (!report) continue;
        ObjectDetection det;
        det.place = p;
        det.objectClass = classes[c].name();
        det.form = ObjectDetection::Form::Count;
        det.count = k;
        s.updates.emplace_back(DetectObject{det});
      }
    }
    previous = p;
    steps.push_back(std::move(s));
  }
  return steps;
}

}  // namespace loci
