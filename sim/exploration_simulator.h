// Simulates the robot exploring a floor plan, producing the instance-knowledge update
// stream the conceptual map consumes. Everything random comes from one seed.
//
// Ground truth (drawn once, at construction):
//  - each room's property values: the floor plan's, or drawn from p(value | category);
//  - for each room and object class, the true count n ~ Poisson(lambda(category)) of the
//    knowledge's object model, each object at a uniformly drawn place of the room, and
//    at most one spurious detection, with probability 1 - tn of the class's detector, at
//    a uniformly drawn place of the room.
// The walk (run()), one step per entry of the scripted exploration:
//  - first visit of a place: AddPlace from the previous place (the edge comes with it;
//    door places carry door = true, or are added plain and then marked, see DoorReport);
//    a later visit along a new edge: AddEdge;
//  - first visit of a non-door place: one observation per property of the sensor model,
//    the observed value drawn from the confusion row of the room's true value; and, per
//    object class, a count report: each object at the place is detected with probability
//    tp, plus the spurious detection if it sits here. So a room's total reported count is
//    Binomial(n, tp) + Bernoulli(1 - tn), the detector model of kb/default/detector_model.h.
//    Zero counts are reported as ZeroReports says.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "kb/default/default_knowledge.h"
#include "sim/floor_plan.h"
#include "kb/instance/instance_update.h"
#include "sim/sensor_model.h"

namespace loci {

struct ExplorationSimulatorParams {
  // Likelihood: the classifier reports P(observed | t) over true values t (normalised),
  // the exact evidence under the simulator. Label: it reports the observed value with
  // confidence P(t = observed | observed) under a uniform prior.
  enum class ObservationForm { Likelihood, Label };
  // When a count of zero is reported: at the first place visited in each room (so that
  // every visited room is known to have been searched), at every place, or never.
  enum class ZeroReports { FirstPlaceOfRoom, EveryPlace, Never };
  // Door places: added with door = true, or added plain and then marked (MarkDoor).
  enum class DoorReport { OnAddPlace, MarkDoor };

  std::uint64_t seed = 1;
  ObservationForm observationForm = ObservationForm::Likelihood;
  ZeroReports zeroReports = ZeroReports::FirstPlaceOfRoom;
  DoorReport doorReport = DoorReport::OnAddPlace;
  std::string detectorContext = DefaultKnowledge::kInRoom;
};

struct RoomTruth {
  std::string room;
  std::size_t category = 0;                    // index into the knowledge's categories
  std::map<std::string, std::size_t> values;   // property -> true value index
  std::vector<std::size_t> objectCount;        // per object class (knowledge order)
  std::map<PlaceId, std::vector<std::size_t>> objectsAt;  // place -> count per class
  std::vector<std::optional<PlaceId>> spuriousAt;         // per class
};

struct SimulationStep {
  std::size_t index = 0;  // position in the exploration
  PlaceId place = 0;
  std::optional<std::size_t> room;  // the place's room in the floor plan
  std::vector<InstanceUpdate> updates;
  std::map<std::string, std::size_t> observedValues;  // property -> observed value index
};

class ExplorationSimulator {
 public:
  // The references must outlive the simulator. Throws InvalidArgument when the plan,
  // knowledge and sensors do not fit together.
  ExplorationSimulator(const FloorPlan& plan, const DefaultKnowledge& knowledge, const SensorModel& sensors,
                       ExplorationSimulatorParams params = {});

  const std::vector<RoomTruth>& truth() const { return truth_; }
  // The whole walk; the same seed gives the same steps.
  std::vector<SimulationStep> run() const;

 private:
  const FloorPlan& plan_;
  const DefaultKnowledge& knowledge_;
  const SensorModel& sensors_;
  ExplorationSimulatorParams params_;
  std::vector<RoomTruth> truth_;
};

}  // namespace loci
