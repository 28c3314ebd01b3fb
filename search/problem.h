// The explicit object-search problem (docs/object-search.md, "The explicit problem"):
// configurations with their prior, actions with costs and detection probabilities,
// travel between places, the stop threshold and the constant future cost of eq. (7).
// Numbers only; read from and written to one JSON document, every check naming the
// JSON path of the offending value (DataError).
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace loci::search {

// Configuration probabilities plus `absent` must sum to 1 within this.
inline constexpr double kProbabilitySumTolerance = 1e-9;

// A relational description of where the target may be, ending in a room
// ("book IN box ON table1 IN room1"). Configurations are mutually exclusive.
struct Configuration {
  std::string id;
  std::size_t room = 0;  // index into Problem::rooms()
  double p = 0;          // prior probability
};

// detect(a, c): the probability that the action finds the target when it is in c.
struct Detection {
  std::size_t configuration = 0;
  double p = 0;
};

// The costs of an action once `action` has been executed (and failed) before it: e.g.
// the indirect search found the table, so the search on the table is cheaper.
struct CostAfterFailure {
  std::size_t action = 0;
  double costSuccess = 0;
  double costFailure = 0;
};

// A search strategy (direct, indirect or mixed) in one room.
struct Action {
  std::string id;
  std::size_t room = 0;
  double costSuccess = 0;  // expected cost when it finds the target (before travel)
  double costFailure = 0;  // cost when it does not (before travel)
  std::vector<Detection> detect;              // ascending configuration; unlisted: 0
  std::vector<CostAfterFailure> afterFailed;  // optional cheaper costs
};

// One listed travel pair between two places (see ProblemData), symmetric.
struct TravelLeg {
  std::size_t a = 0, b = 0;  // place indices
  double cost = 0;
};

// The problem as plain data. Places are the rooms (place r = room r), then the start
// when it is not one of the rooms (place rooms.size()).
struct ProblemData {
  std::string target;
  std::string start;
  std::vector<std::string> rooms;
  std::vector<TravelLeg> travel;  // in document order
  double absent = 0;
  double stopThreshold = 0.05;
  double futureCost = 0;  // Ē of eq. (7)
  std::vector<Configuration> configurations;
  std::vector<Action> actions;
};

class Problem {
 public:
  // Validates; a bad value is a DataError naming its JSON path (/actions/2/cost_success).
  explicit Problem(ProblemData data);
  static Problem fromJson(const nlohmann::json& doc);
  // `name` stands for the document in a syntax error (FormatError).
  static Problem fromJsonText(const std::string& text, const std::string& name = "<problem>");
  // DataError paths are prefixed with the file name: "problem.json:/rooms/1".
  static Problem fromFile(const std::string& path);
  nlohmann::ordered_json toJson() const;

  const ProblemData& data() const { return data_; }
  const std::string& target() const { return data_.target; }
  const std::vector<std::string>& rooms() const { return data_.rooms; }
  std::size_t numRooms() const { return data_.rooms.size(); }
  std::size_t numConfigurations() const { return data_.configurations.size(); }
  std::size_t numActions() const { return data_.actions.size(); }
  const Configuration& configuration(std::size_t c) const { return data_.configurations.at(c); }
  const Action& action(std::size_t a) const { return data_.actions.at(a); }
  double absent() const { return data_.absent; }
  double stopThreshold() const { return data_.stopThreshold; }
  double futureCost() const { return data_.futureCost; }

  std::size_t numPlaces() const { return numPlaces_; }
  std::size_t startPlace() const { return startPlace_; }
  const std::string& placeName(std::size_t place) const;
  // The cheapest travel between two places over the listed pairs (infinity when none).
  double travelCost(std::size_t fromPlace, std::size_t toPlace) const {
    return travel_[fromPlace * numPlaces_ + toPlace];
  }
  const std::vector<std::size_t>& configurationsIn(std::size_t room) const { return roomConfigurations_.at(room); }
  const std::vector<std::size_t>& actionsIn(std::size_t room) const { return roomActions_.at(room); }

  std::optional<std::size_t> findConfiguration(const std::string& id) const;
  std::optional<std::size_t> findAction(const std::string& id) const;
  std::optional<std::size_t> findRoom(const std::string& id) const;
  std::size_t actionIndex(const std::string& id) const;  // throws InvalidArgument

  void print(std::ostream& os) const;
  bool equals(const Problem& other, double tol = 1e-9) const;

  // The actions packed for the planners' inner loops (derived from data(), unchecked):
  // detections and after_failed entries of action a are the ranges given by packed(a).
  struct PackedAction {
    std::size_t room;
    double costSuccess, costFailure;
    std::uint32_t detectBegin, detectEnd, afterBegin, afterEnd;
  };
  const PackedAction& packed(std::size_t a) const { return packed_[a]; }
  const Detection& packedDetection(std::size_t i) const { return packedDetect_[i]; }
  const CostAfterFailure& packedAfter(std::size_t i) const { return packedAfter_[i]; }

 private:
  void validate() const;
  void index();

  ProblemData data_;
  std::size_t numPlaces_ = 0, startPlace_ = 0;
  std::vector<double> travel_;  // numPlaces x numPlaces, shortest paths
  std::vector<std::vector<std::size_t>> roomConfigurations_, roomActions_;
  std::vector<PackedAction> packed_;
  std::vector<Detection> packedDetect_;
  std::vector<CostAfterFailure> packedAfter_;
};

}  // namespace loci::search
