"""The Python module's conceptual map and scene reasoning, against the loci CLI's JSON
(a separate path through the library) and against the laws the beliefs must obey.

usage: test_python_map_scene.py SOURCE_DIR LOCI_CLI
"""
import json
import math
import subprocess
import sys

import loci
from python_checks import cli_json, expect_raises


def check_map(src, cli):
    files = [loci.KnowledgeBase.default_file(), f"{src}/examples/map/site-example.yaml"]
    kb = loci.KnowledgeBase(files)
    assert len(kb.categories) == 11 and "computer" in kb.object_classes
    origin = kb.provenance("objects/classes/computer/given/doubleoffice")
    assert origin["file"].endswith("site-example.yaml"), origin

    instances = f"{src}/examples/map/instances-example.json"
    m = loci.ConceptualMap(kb)
    report = m.apply_file(instances)
    assert report.kind in ("rebuild", "structural") and report.converged and report.areas == 3

    want = cli_json(cli, "map", "run", "--kb", files[0], "--kb", files[1], "--instances", instances)
    assert [a["id"] for a in want["areas"]] == m.areas
    labels = m.map_labelling()
    for area in want["areas"]:
        a = area["id"]
        got = m.category_belief(a)
        assert abs(sum(got.values()) - 1.0) < 1e-9
        for name, p in area["category"].items():
            assert abs(got[name] - p) < 1e-6, (a, name, got[name], p)
        assert labels[a] == area["map"], (a, labels[a], area["map"])
        for cls in kb.object_classes:
            counts = m.count_belief(a, cls)
            assert abs(sum(counts) - 1.0) < 1e-9
            assert abs(m.presence(a, cls) - (1.0 - counts[0])) < 1e-12
            assert abs(area["objects"][cls]["present"] - m.presence(a, cls)) < 1e-6
    # P(present | category) = 1 - exp(-lambda) with lambda = -ln(1 - p): a value in (0, 1).
    p = m.presence_given_category("computer", "doubleoffice")
    assert 0.0 < p < 1.0

    # Incremental: the same document in two halves gives the one-batch beliefs.
    doc = json.load(open(instances))
    first = {"places": doc["places"], "edges": doc["edges"]}
    second = {"places": [], "observations": doc["observations"], "detections": doc["detections"]}
    inc = loci.ConceptualMap(kb)
    inc.apply_json(json.dumps(first))
    r = inc.apply_json(json.dumps(second))
    assert r.kind == "evidence", r.kind
    for a in m.areas:
        for name, p in m.category_belief(a).items():
            assert abs(inc.category_belief(a)[name] - p) < 1e-6
    assert m.report()["areas"][0]["id"] == m.areas[0]

    expect_raises(loci.FormatError, lambda: inc.apply_json('{"places": [ }'), "line 1")
    expect_raises(loci.DataError, lambda: inc.apply_json('{"places": [{"id": 1, "x": 0, "y": 0, "colour": 3}]}'),
                  "/places/0")
    expect_raises(loci.Error, lambda: m.presence(m.areas[0], "unicorn"), "unicorn")
    return 5


def check_unmark_door(src, cli):
    """Un-marking door place 7 (mark_door and a "doors" document) joins its two areas, as a
    file where place 7 was never a door gives them through the CLI."""
    import os
    import tempfile
    files = [loci.KnowledgeBase.default_file(), f"{src}/examples/map/site-example.yaml"]
    kb = loci.KnowledgeBase(files)
    instances = f"{src}/examples/map/instances-example.json"
    doc = json.load(open(instances))
    for p in doc["places"]:
        if p["id"] == 7:
            p["door"] = False
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "no-door-7.json")
        json.dump(doc, open(path, "w"))
        want = cli_json(cli, "map", "run", "--kb", files[0], "--kb", files[1], "--instances", path)
    assert len(want["areas"]) == 2

    by_call, by_json = loci.ConceptualMap(kb), loci.ConceptualMap(kb)
    for m in (by_call, by_json):
        m.apply_file(instances)
        assert len(m.areas) == 3
    expect_raises(loci.InvalidArgument, lambda: by_call.property_belief(7, "appearance"), "no area")
    r = by_call.mark_door(7, False)
    assert r.kind == "structural" and r.areas == 2, r.as_dict()
    r = by_json.apply_json('{"doors": [{"place": 7, "door": false}]}')
    assert r.kind == "structural" and r.areas == 2, r.as_dict()
    expect_raises(loci.DataError, lambda: by_json.apply_json('{"doors": [{"place": 70, "door": false}]}'),
                  "/doors/0/place")
    for m in (by_call, by_json):
        area = {p: a for a in m.areas for p in m.area_places(a)}
        assert area[3] == area[7] == area[8]
        # Area ids differ from a fresh run's: each CLI area must match one area's beliefs.
        got = [m.category_belief(a) for a in m.areas]
        for row in want["areas"]:
            assert any(all(abs(g[c] - p) < 1e-6 for c, p in row["category"].items()) for g in got), row
        b = m.property_belief(7, "appearance")
        assert abs(sum(b.values()) - 1.0) < 1e-9
    # And back to a door: three areas again.
    assert by_call.mark_door(7).areas == 3
    return 1


def check_labelling_certificate(src, cli):
    """map_labelling_certified: its certificate is the CLI's (`map_labelling` of `loci map run
    --json`) on the junction-tree path and the C++ report's on the TRW-S path (forced by a
    clique limit of 1), where the labelling scores what the junction tree's does."""
    files = [loci.KnowledgeBase.default_file(), f"{src}/examples/map/site-example.yaml"]
    kb = loci.KnowledgeBase(files)
    instances = f"{src}/examples/map/instances-example.json"
    want = cli_json(cli, "map", "run", "--kb", files[0], "--kb", files[1], "--instances", instances)
    by_path = {}
    for limit in (None, 1.0):
        m = loci.ConceptualMap(kb) if limit is None else loci.ConceptualMap(kb, exact_map_max_clique_entries=limit)
        m.apply_file(instances)
        got = m.map_labelling_certified()
        ref = want["map_labelling"] if limit is None else m.report()["map_labelling"]
        assert got.method == ref["method"] and got.exact == ref["certified"], (got, ref)
        assert abs(got.gap - ref["gap"]) < 1e-12 and got.stop_reason == ref["stop_reason"], (got, ref)
        assert got.categories == m.map_labelling()
        by_path[got.method] = got
    jt, trws = by_path["jt"], by_path["trws"]
    assert jt.exact and jt.gap == 0.0 and jt.stop_reason == "exact"
    assert {a["id"]: a["map"] for a in want["areas"]} == jt.categories
    # Three areas in a chain: TRW-S is exact on a tree and certifies the optimum.
    assert trws.exact and trws.stop_reason == "converged" and trws.gap >= -1e-9, trws
    assert abs(trws.log_score - jt.log_score) < 1e-9 * max(1.0, abs(jt.log_score)), (trws.log_score, jt.log_score)
    expect_raises(loci.InvalidArgument, lambda: loci.ConceptualMap(kb, exact_map_max_clique_entries=0.0), "positive")
    return 1


def check_scene(src, cli):
    path = f"{src}/examples/scenes/book_in_box_on_table.json"
    text = open(path).read()
    got = loci.reason_scene(text)
    want = cli_json(cli, "scene", path)
    assert got["method"] == want["method"] and got["description"] == want["description"]
    key = lambda r: (r["relation"], tuple(r["args"]))
    wanted = {key(r): r for r in want["relations"]}
    assert len(got["relations"]) == len(wanted)
    for r in got["relations"]:
        w = wanted[key(r)]
        assert abs(r["marginal"] - w["marginal"]) < 1e-9 and r["map"] == w["map"], (r, w)
    assert math.isfinite(got["map_log_probability"])
    approx = loci.reason_scene(text, method="approximate")
    assert approx["method"] == "approximate" and approx["feasible"]
    expect_raises(loci.InvalidArgument, lambda: loci.reason_scene(text, method="fast"), "fast")
    bad = json.loads(text)
    bad["objects"][0]["pose"]["orientation"] = [2, 0, 0, 0]
    expect_raises(loci.DataError, lambda: loci.reason_scene(json.dumps(bad)), "/objects/0/pose/orientation")
    return 4


def check_planner_example(src):
    """examples/planner/where_to_look.py: the area where a cereal box was seen ranks first."""
    files = [loci.KnowledgeBase.default_file(), f"{src}/examples/map/site-example.yaml"]
    instances = f"{src}/examples/map/instances-example.json"
    args = [sys.executable, f"{src}/examples/planner/where_to_look.py", "cerealbox", "--instances", instances,
            "--kb", files[0], "--kb", files[1], "--at", "0", "0", "--json"]
    out = json.loads(subprocess.run(args, check=True, capture_output=True, text=True).stdout)
    rows = out["ranking"]
    m = loci.ConceptualMap(loci.KnowledgeBase(files))
    m.apply_file(instances)
    assert sorted(r["area"] for r in rows) == m.areas
    assert [r["score"] for r in rows] == sorted((r["score"] for r in rows), reverse=True)
    for r in rows:
        assert abs(r["score"] - r["p_present"] * math.exp(-r["distance"] / 10.0)) < 1e-12
    seen_at = {a for a in m.areas if 8 in m.area_places(a)}  # the detection's place
    assert rows[0]["area"] in seen_at, rows
    assert m.place_position(8) == (3.0, -2.0)
    expect_raises(loci.InvalidArgument, lambda: m.place_position(999), "999")
    bad = subprocess.run(args[:2] + ["unicorn", "--instances", instances], capture_output=True, text=True)
    assert bad.returncode == 2 and "unknown object class" in bad.stderr
    return 1


def check_scene_in_map(src, cli):
    """apply_scene and relation_probability against `loci map run --scene --query --json`."""
    ex = f"{src}/examples/search"
    files = [loci.KnowledgeBase.default_file(), f"{ex}/landmarks.yaml"]
    scene = open(f"{ex}/office_scene_book.json").read()
    queries = ["book ON table IN 7", "book IN box ON table IN 12"]
    args = ["map", "run", "--kb", files[0], "--kb", files[1], "--instances", f"{ex}/office_map.json",
            "--scene", f"7={ex}/office_scene_book.json"]
    for q in queries:
        args += ["--query", q]
    want = cli_json(cli, *args)
    m = loci.ConceptualMap(loci.KnowledgeBase(files))
    m.apply_file(f"{ex}/office_map.json")
    got = m.apply_scene("7", scene)
    assert got["detections"] == want["scenes"][0]["detections"], (got, want["scenes"])
    for area in want["areas"]:
        for name, p in area["category"].items():
            assert abs(m.category_belief(area["id"])[name] - p) < 1e-6
    for q, w in zip(queries, want["queries"]):
        a = m.relation_probability(q, {"7": scene})
        assert abs(a["p"] - w["p"]) < 1e-9 and a["target_class"] == "book", (a, w)
    expect_raises(loci.InvalidArgument, lambda: m.relation_probability("book NEAR table IN 7"), "expected TARGET")
    expect_raises(loci.InvalidArgument, lambda: m.apply_scene("area99", scene), "area99")
    return 1


def main():
    src, cli = sys.argv[1], sys.argv[2]
    n = (check_map(src, cli) + check_labelling_certificate(src, cli) + check_unmark_door(src, cli) +
         check_scene(src, cli) + check_planner_example(src) + check_scene_in_map(src, cli))
    print(f"python map and scene bindings: {n} check groups passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
