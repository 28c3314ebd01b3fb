// The Python module's object-search part, `loci.search`: the explicit problem from a dict
// or JSON text (docs/object-search.md), planning, and the loop a planner written in
// Python runs itself: next_action(state), state.fail(action), next_action(state) ...
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "bindings/python/bindings.h"
#include "engine/base/error.h"
#include "search/belief_state.h"
#include "search/planner.h"
#include "search/problem.h"
#include "search/sequence_cost.h"

namespace py = pybind11;

namespace loci::python {
namespace {

using search::BeliefState;
using search::Planner;
using search::Problem;

search::Policy policyNamed(const std::string& name) {
  std::string known;
  for (search::Policy p : search::kPolicies) {
    if (search::toString(p) == name) return p;
    known += (known.empty() ? "" : ", ") + search::toString(p);
  }
  throw InvalidArgument("search: unknown policy '" + name + "' (expected one of: " + known + ")");
}

std::size_t actionOf(const Problem& p, const py::object& action) {
  if (py::isinstance<py::str>(action)) return p.actionIndex(action.cast<std::string>());
  const std::optional<long long> a = integerOf(action);
  if (!a) throw InvalidArgument("search: an action is named by its id (str) or its index (int)");
  if (*a < 0 || static_cast<std::size_t>(*a) >= p.numActions())
    throw InvalidArgument("search: no action " + std::to_string(*a));
  return static_cast<std::size_t>(*a);
}

py::list actionIds(const Problem& p, const std::vector<std::size_t>& actions) {
  py::list out;
  for (std::size_t a : actions) out.append(p.action(a).id);
  return out;
}

py::dict sequenceDict(const Problem& p, const search::SequenceCost& c) {
  py::list steps;
  for (const search::SequenceStep& s : c.steps) {
    py::dict d;
    d["action"] = p.action(s.action).id;
    d["success_probability"] = s.successProbability;
    d["cost_success"] = s.costs.success;
    d["cost_failure"] = s.costs.failure;
    d["failure_probability"] = s.failure;
    d["cost"] = s.cost;
    steps.append(d);
  }
  py::dict d;
  d["expected_cost"] = c.expectedCost;
  d["failure_probability"] = c.failureProbability;
  d["stop"] = search::toString(c.stop);
  d["steps"] = steps;
  return d;
}

// A belief state from {configuration id: p, "absent": p}; unlisted configurations are 0.
BeliefState stateFrom(const Problem& p, const std::map<std::string, double>& belief,
                      const std::vector<std::string>& executed, const std::optional<std::string>& place) {
  std::vector<double> b(p.numConfigurations() + 1, 0.0);
  for (const auto& [id, prob] : belief) {
    if (id == "absent") {
      b.back() = prob;
      continue;
    }
    const auto c = p.findConfiguration(id);
    if (!c) throw InvalidArgument("search: no configuration '" + id + "'");
    b[*c] = prob;
  }
  std::vector<std::size_t> done;
  for (const std::string& a : executed) done.push_back(p.actionIndex(a));
  std::size_t at = p.startPlace();
  if (place) {
    const auto r = p.findRoom(*place);
    if (!r && *place != p.placeName(p.startPlace())) throw InvalidArgument("search: no place '" + *place + "'");
    at = r ? *r : p.startPlace();
  }
  return BeliefState(p, b, done, at);
}

void bindProblem(py::module_& s) {
  py::class_<Problem>(s, "Problem", "An explicit search problem: numbers only (docs/object-search.md).")
      .def_static(
          "from_json", [](const std::string& text) { return Problem::fromJsonText(text); }, py::arg("text"),
          "Reads the JSON document; a malformed one raises loci.DataError naming the JSON path.")
      .def_static(
          "from_dict",
          [](const py::dict& d) {
            return Problem::fromJsonText(jsonText(d), "<dict>");
          },
          py::arg("doc"), "The same from a dict (as json.loads gives it).")
      .def_static("from_file", &Problem::fromFile, py::arg("path"), "The same from a JSON file.")
      .def("to_json", [](const Problem& p) { return p.toJson().dump(); }, "The document (exact round trip).")
      .def("to_dict", [](const Problem& p) { return toPython(p.toJson()); }, "The document as a dict.")
      .def_property_readonly("target", &Problem::target, "The object searched for.")
      .def_property_readonly("rooms", &Problem::rooms, "The room ids.")
      .def_property_readonly("actions",
                             [](const Problem& p) {
                               std::vector<std::string> out;
                               for (std::size_t a = 0; a < p.numActions(); ++a) out.push_back(p.action(a).id);
                               return out;
                             },
                             "The action ids.")
      .def_property_readonly("configurations", [](const Problem& p) {
        std::vector<std::string> out;
        for (std::size_t c = 0; c < p.numConfigurations(); ++c) out.push_back(p.configuration(c).id);
        return out;
      }, "The configuration ids.")
      .def("__repr__", [](const Problem& p) {
        return reprOf("search.Problem", "target '" + p.target() + "', " + std::to_string(p.rooms().size()) +
                                            " rooms, " + std::to_string(p.numActions()) + " actions, " +
                                            std::to_string(p.numConfigurations()) + " configurations");
      });
}

void bindState(py::module_& s) {
  py::class_<BeliefState>(s, "BeliefState",
                          "The belief over configurations and absent, the executed actions and the robot's place.")
      .def(py::init<const Problem&>(), py::arg("problem"), py::keep_alive<1, 2>(), "The prior, at the start.")
      .def(py::init(&stateFrom), py::arg("problem"), py::arg("belief"), py::arg("executed") = std::vector<std::string>{},
           py::arg("place") = std::nullopt, py::keep_alive<1, 2>(),
           "A given belief {configuration: p, 'absent': p} (sum 1), executed action ids, the robot's place.")
      .def_property_readonly("belief",
                             [](const BeliefState& b) {
                               std::map<std::string, double> out;
                               for (std::size_t c = 0; c < b.problem().numConfigurations(); ++c)
                                 out[b.problem().configuration(c).id] = b.probability(c);
                               out["absent"] = b.absent();
                               return out;
                             },
                             "{configuration id: p, 'absent': p}.")
      .def_property_readonly("absent", &BeliefState::absent, "P(the object is in no configuration).")
      .def_property_readonly(
          "place", [](const BeliefState& b) { return b.problem().placeName(b.place()); }, "Where the robot is.")
      .def_property_readonly("executed",
                             [](const BeliefState& b) { return actionIds(b.problem(), b.history()); },
                             "The executed action ids, in order.")
      .def_property_readonly(
          "stop_reason", [](const BeliefState& b) { return search::toString(b.stopReason()); },
          "Why the search stops here, or 'none'.")
      .def_property_readonly("stopped",
                             [](const BeliefState& b) { return b.stopReason() != search::StopReason::None; },
                             "Whether the search has stopped.")
      .def(
          "room_probability",
          [](const BeliefState& b, const std::string& room) {
            const auto r = b.problem().findRoom(room);
            if (!r) throw InvalidArgument("search: no room '" + room + "'");
            return b.roomProbability(*r);
          },
          py::arg("room"), "P(the object is in the room).")
      .def(
          "success_probability",
          [](const BeliefState& b, const py::object& a) { return b.successProbability(actionOf(b.problem(), a)); },
          py::arg("action"), "p = sum_c b(c) detect(action, c).")
      .def(
          "costs",
          [](const BeliefState& b, const py::object& a) {
            const search::ActionCosts k = b.costs(actionOf(b.problem(), a));
            return std::make_pair(k.success, k.failure);
          },
          py::arg("action"), "(cost of success, cost of failure), travel and after_failed included.")
      .def(
          "fail", [](BeliefState& b, const py::object& a) { b.fail(actionOf(b.problem(), a)); }, py::arg("action"),
          "Bayes' rule after the action failed (eq. 2); the robot is then in its room.")
      .def("__repr__", [](const BeliefState& b) {
        return reprOf("search.BeliefState", "at '" + b.problem().placeName(b.place()) + "', " +
                                                std::to_string(b.history().size()) + " actions executed, absent " +
                                                std::to_string(b.absent()));
      });
}

}  // namespace

void bindSearch(py::module_& m) {
  py::module_ s = m.def_submodule("search", "Object search: explicit problems, beliefs and the policies");
  bindProblem(s);
  bindState(s);
  bindSearchDerivation(s);
  py::class_<Planner>(s, "Planner", "A policy: 'eq7', 'eq8', 'eq9' (decomposed) or 'exhaustive', with a depth.")
      .def(py::init([](const std::string& policy, std::size_t depth) { return Planner({policyNamed(policy), depth}); }),
           py::arg("policy") = "eq8", py::arg("depth") = 3)
      .def_property_readonly(
          "policy", [](const Planner& p) { return search::toString(p.params().policy); }, "The policy's name.")
      .def_property_readonly(
          "depth", [](const Planner& p) { return p.params().depth; }, "The look-ahead depth.")
      .def(
          "next_action",
          [](const Planner& p, const BeliefState& b) -> std::optional<std::string> {
            std::optional<std::size_t> a;
            {
              py::gil_scoped_release release;
              a = p.nextAction(b);
            }
            if (!a) return std::nullopt;
            return b.problem().action(*a).id;
          },
          py::arg("state"), "The action to take next, or None once the search has stopped.")
      .def(
          "plan",
          [](const Planner& p, const Problem& problem) {
            search::Plan plan;
            {
              py::gil_scoped_release release;
              plan = p.plan(problem);
            }
            py::dict d = sequenceDict(problem, plan.cost);
            d["policy"] = search::toString(p.params().policy);
            d["depth"] = p.params().depth;
            d["sequence"] = actionIds(problem, plan.sequence);
            d["ms_per_action"] = plan.msPerAction;
            return d;
          },
          py::arg("problem"),
          "The sequence under repeated failure: {policy, depth, sequence, expected_cost, ms_per_action, stop, steps}.")
      .def("__repr__", [](const Planner& p) {
        return reprOf("search.Planner", search::toString(p.params().policy) + ", depth " +
                                            std::to_string(p.params().depth));
      });
  s.def(
      "expected_cost",
      [](const Problem& problem, const std::vector<std::string>& sequence) {
        std::vector<std::size_t> seq;
        for (const std::string& a : sequence) seq.push_back(problem.actionIndex(a));
        return sequenceDict(problem, search::evaluateSequence(BeliefState(problem), seq));
      },
      py::arg("problem"), py::arg("sequence"),
      "Eqs. (4)-(6) for a given action sequence from the prior, E = 0 at the stop.");
}

}  // namespace loci::python
