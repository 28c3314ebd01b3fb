// Shared inputs of the planner tests: the issue's example problem, extended by a second
// strategy for a configuration and a cost that drops once the table was found.
#pragma once

#include <nlohmann/json.hpp>

namespace loci::searchtest {

inline nlohmann::json issueProblem() {
  return nlohmann::json::parse(R"({
    "target": "book", "start": "corridor", "rooms": ["room1", "room2"],
    "travel": [["corridor", "room1", 10.0], ["corridor", "room2", 15.0], ["room1", "room2", 20.0]],
    "absent": 0.05, "stop_threshold": 0.05, "future_cost": 200.0,
    "configurations": [
      {"id": "book ON table1 IN room1", "room": "room1", "p": 0.30},
      {"id": "book IN room1", "room": "room1", "p": 0.25},
      {"id": "book IN crate IN room2", "room": "room2", "p": 0.40}],
    "actions": [
      {"id": "table1 then book ON table1", "room": "room1", "cost_success": 8.0, "cost_failure": 14.0,
       "detect": {"book ON table1 IN room1": 0.8}},
      {"id": "book in room1", "room": "room1", "cost_success": 12.0, "cost_failure": 25.0,
       "detect": {"book IN room1": 0.7, "book ON table1 IN room1": 0.3}},
      {"id": "book ON table1, direct", "room": "room1", "cost_success": 10.0, "cost_failure": 18.0,
       "detect": {"book ON table1 IN room1": 0.6},
       "after_failed": [{"action": "table1 then book ON table1", "cost_success": 3.0, "cost_failure": 5.0}]},
      {"id": "crate", "room": "room2", "cost_success": 6.0, "cost_failure": 9.0,
       "detect": {"book IN crate IN room2": 0.9}}]
  })");
}

}  // namespace loci::searchtest
