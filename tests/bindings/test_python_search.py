"""The Python module's object search (loci.search) against the loci CLI's JSON (a separate
path through the library) and against eqs. (2), (4)-(6) written out here in plain Python.

usage: test_python_search.py SOURCE_DIR LOCI_CLI
"""
import itertools
import json
import os
import sys
import tempfile

import numpy as np

import loci
from python_checks import cli_json, expect_raises


class Reference:
    """The document's meaning, directly: conditioning on all failures, shortest travel."""

    def __init__(self, doc):
        self.doc = doc
        places = list(doc["rooms"]) + ([doc["start"]] if doc["start"] not in doc["rooms"] else [])
        inf = float("inf")
        self.dist = {a: {b: (0.0 if a == b else inf) for b in places} for a in places}
        for a, b, c in doc["travel"]:
            self.dist[a][b] = self.dist[b][a] = min(self.dist[a][b], c)
        for k, i, j in itertools.product(places, places, places):
            self.dist[i][j] = min(self.dist[i][j], self.dist[i][k] + self.dist[k][j])
        self.actions = {a["id"]: a for a in doc["actions"]}

    def posterior(self, failed):
        w = {}
        for c in self.doc["configurations"]:
            x = c["p"]
            for a in failed:
                x *= 1 - self.actions[a]["detect"].get(c["id"], 0.0)
            w[c["id"]] = x
        w["absent"] = self.doc["absent"]
        z = sum(w.values())
        return {k: v / z for k, v in w.items()}

    def expected_cost(self, sequence):
        q, cost, place, failed = 1.0, 0.0, self.doc["start"], []
        for a in sequence:
            b = self.posterior(failed)
            rooms = {r: sum(b[c["id"]] for c in self.doc["configurations"] if c["room"] == r) for r in self.doc["rooms"]}
            if all(m < self.doc["stop_threshold"] for m in rooms.values()):
                break
            act = self.actions[a]
            p = sum(b[c] * d for c, d in act["detect"].items())
            cs, cf = act["cost_success"], act["cost_failure"]
            for f in act.get("after_failed", []):
                if f["action"] in failed:
                    cs, cf = min(cs, f["cost_success"]), min(cf, f["cost_failure"])
            t = self.dist[place][act["room"]]
            cost += q * (p * (cs + t) + (1 - p) * (cf + t))
            q *= 1 - p
            failed.append(a)
            place = act["room"]
        return cost



KNOWLEDGE = """
schema: loci-knowledge/1
categories: [hallway, office, bathroom]
connectivity:
  default: 0.1
  hallway: {hallway: 0.5, office: 1.0, bathroom: 0.2}
properties:
  appearance:
    values: [hallway, office, bathroom]
    given:
      hallway: {mode: hallway, p: 0.8}
      office: {mode: office, p: 0.8}
      bathroom: {mode: bathroom, p: 0.8}
objects:
  default_presence: 0.1
  classes:
    book: {given: {hallway: 0.0, office: 0.8, bathroom: 0.05}}
    table: {given: {hallway: 0.3, office: 0.9, bathroom: 0.05}}
    box: {given: {hallway: 0.2, office: 0.5, bathroom: 0.1}}
detectors:
  default: {true_positive: 0.8, true_negative: 0.8}
relations:
  book: {on: {table: 0.4}, in: {box: 0.3}}
  box: {on: {table: 0.5}}
"""

MAP = {
    "places": [{"id": 1, "x": 0, "y": 0}, {"id": 2, "x": 2, "y": 0}, {"id": 3, "x": 2, "y": 1.5, "door": True},
               {"id": 4, "x": 1.5, "y": 3}, {"id": 5, "x": 3, "y": 3}, {"id": 6, "x": 0, "y": -1.5, "door": True}],
    "edges": [[1, 2], [2, 3], [3, 4], [4, 5], [1, 6]],
    "observations": [{"place": 1, "property": "appearance", "label": "hallway", "confidence": 0.9},
                     {"place": 4, "property": "appearance", "label": "office", "confidence": 0.9}]}


def check_derivation(cli):
    """derive_problem against `loci search problem --json` on a hallway, an office and a frontier."""
    tmp = tempfile.mkdtemp()
    kb_file, map_file = os.path.join(tmp, "kb.yaml"), os.path.join(tmp, "map.json")
    open(kb_file, "w").write(KNOWLEDGE)
    json.dump(MAP, open(map_file, "w"))
    m = loci.ConceptualMap(loci.KnowledgeBase([kb_file]))
    m.apply_file(map_file)
    derived = loci.search.derive_problem(m, "book", views=40, cell=0.2)
    want = cli_json(cli, "search", "problem", "--kb", kb_file, "--map", map_file, "--target", "book",
                    "--views", "40", "--cell", "0.2")
    doc = derived.problem.to_dict()
    assert doc == want, (doc, want)
    assert abs(sum(c["p"] for c in doc["configurations"]) + doc["absent"] - 1) < 1e-9
    rooms = derived.rooms
    assert [r["id"] for r in rooms] == doc["rooms"] and rooms[-1]["placeholder"]
    assert abs(sum(rooms[-1]["category_belief"].values()) - 1) < 1e-12
    plan = loci.search.Planner("eq8", 2).plan(derived.problem)
    assert plan["sequence"] and all(a in {x["id"] for x in doc["actions"]} for a in plan["sequence"])
    expect_raises(loci.InvalidArgument, lambda: loci.search.derive_problem(m, "teapot"), "teapot")


def main():
    src, cli = sys.argv[1], sys.argv[2]
    path = f"{src}/examples/search/book_two_rooms.json"
    doc = json.load(open(path))
    problem = loci.search.Problem.from_dict(doc)
    assert problem.to_dict() == doc
    assert loci.search.Problem.from_json(problem.to_json()).to_json() == problem.to_json()
    assert loci.search.Problem.from_file(path).to_dict() == doc
    assert problem.target == "book" and problem.rooms == ["room1", "room2"]
    assert len(problem.actions) == len(doc["actions"])
    ref = Reference(doc)

    # Plans against the CLI, and the loop next_action / fail against the plan.
    for policy in ("eq7", "eq8", "eq9", "exhaustive"):
        for depth in (1, 3):
            planner = loci.search.Planner(policy, depth)
            assert planner.policy == policy and planner.depth == depth
            plan = planner.plan(problem)
            want = cli_json(cli, "search", "plan", path, "--policy", policy, "--depth", str(depth))
            assert plan["sequence"] == want["sequence"], (policy, depth)
            assert abs(plan["expected_cost"] - want["expected_cost"]) < 1e-9 * want["expected_cost"]
            assert plan["stop"] == want["stop"]
            assert abs(plan["expected_cost"] - ref.expected_cost(plan["sequence"])) < 1e-9 * plan["expected_cost"]
            state = loci.search.BeliefState(problem)
            seq = []
            while (a := planner.next_action(state)) is not None:
                seq.append(a)
                state.fail(a)
                b, r = state.belief, ref.posterior(seq)
                assert all(abs(b[k] - r[k]) < 1e-12 for k in r), (b, r)
            assert seq == plan["sequence"] and state.stopped and state.executed == seq
            assert state.stop_reason == plan["stop"]

    # Bayes' rule and costs of one step, by hand.
    state = loci.search.BeliefState(problem)
    a = "table1, then book ON table1"
    assert abs(state.success_probability(a) - 0.04 * 0.9) < 1e-15
    assert state.costs(a) == (6.0 + 6.0, 9.0 + 6.0)  # travel from the corridor
    state.fail(a)
    assert state.place == "room1"
    assert state.costs("table1, box, then book IN box") == (4.0, 6.0)  # table known, no travel
    assert abs(state.belief["book ON table1 IN room1"] - 0.004 / (1 - 0.036)) < 1e-15
    assert abs(state.room_probability("room2") - 0.34 / (1 - 0.036)) < 1e-12
    expect_raises(loci.InvalidArgument, lambda: state.fail(a), "already executed")
    # An action by its index, an int or a numpy integer; anything else is refused.
    expect_raises(loci.InvalidArgument, lambda: state.fail(np.int64(problem.actions.index(a))), "already executed")
    expect_raises(loci.InvalidArgument, lambda: state.fail(1.5), "its index (int)")
    expect_raises(loci.InvalidArgument, lambda: state.fail(-1), "no action -1")

    # A Python planner's own belief: everything in the crate.
    mine = loci.search.BeliefState(problem, {"book IN crate IN room2": 1.0})
    assert loci.search.Planner().next_action(mine) == "crate, then book IN crate"
    later = loci.search.BeliefState(problem, {"book IN crate IN room2": 0.5, "absent": 0.5},
                                    executed=["sweep room2"], place="room2")
    assert later.place == "room2" and later.executed == ["sweep room2"]
    expect_raises(loci.InvalidArgument, lambda: loci.search.BeliefState(problem, {"book IN crate IN room2": 0.5}), "sum")

    # The expected cost of any sequence, and the errors.
    order = [x["id"] for x in doc["actions"]][::-1]
    got = loci.search.expected_cost(problem, order)
    assert abs(got["expected_cost"] - ref.expected_cost(order)) < 1e-9 * got["expected_cost"]
    expect_raises(loci.InvalidArgument, lambda: loci.search.Planner("eq10"), "unknown policy")
    bad = dict(doc, absent=0.5)
    expect_raises(loci.DataError, lambda: loci.search.Problem.from_dict(bad), "/configurations")
    bad = json.loads(json.dumps(doc))
    bad["actions"][2]["detect"]["book IN sock"] = 0.5
    expect_raises(loci.DataError, lambda: loci.search.Problem.from_dict(bad), "/actions/2/detect/book IN sock")
    check_derivation(cli)
    print("python search bindings: ok")


if __name__ == "__main__":
    main()
