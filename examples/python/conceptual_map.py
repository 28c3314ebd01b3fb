#!/usr/bin/env python3
"""Worked example: the conceptual map from Python.

A robot has explored part of a building (examples/map/instances-example.json: places on
a graph, two of them doors, with what its sensors and object detectors said). The map
segments the places into areas at the doors and infers each area's room category from
the default knowledge (kb/default/conceptual-map.yaml) layered under a site file
(examples/map/site-example.yaml). Then the robot sees a computer at place 9, in the area
that looked like a kitchen; the map updates incrementally, and the beliefs move.

  PYTHONPATH=build/python python3 examples/python/conceptual_map.py
"""
import json
import os
import sys

import loci

EXAMPLES = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SITE = os.path.join(EXAMPLES, "map", "site-example.yaml")
INSTANCES = os.path.join(EXAMPLES, "map", "instances-example.json")
# A later document: a computer seen at place 9 (a dict; JSON text works too).
MORE = {"detections": [{"place": 9, "class": "computer", "count": 1}]}


def knowledge():
    """The shipped default knowledge with the site layer over it (later files win)."""
    return loci.KnowledgeBase([loci.KnowledgeBase.default_file(), SITE])


def beliefs(m, object_class="computer"):
    """{area: {"map": category, "category": {category: p}, "present": P(object_class there)}}."""
    labels = m.map_labelling()
    return {a: {"map": labels[a], "category": m.category_belief(a), "present": m.presence(a, object_class)}
            for a in m.areas}


def explore():
    """The map's beliefs after the instance file and after the later detection."""
    kb = knowledge()
    m = loci.ConceptualMap(kb)
    with open(INSTANCES) as f:
        first = m.apply_json(json.load(f))          # the whole document as one update
    before = beliefs(m)
    second = m.apply_json(MORE)                     # only evidence changed: an incremental update
    return {"kb": kb, "map": m, "reports": [first, second], "before": before, "after": beliefs(m)}


def show(title, areas, m):
    print(title)
    for a, b in areas.items():
        top = sorted(b["category"].items(), key=lambda kv: -kv[1])[:3]
        places = ", ".join(str(p) for p in m.area_places(a))
        print(f"  area {a} (places {places}): {b['map']:<12} "
              + "  ".join(f"{c} {p:.3f}" for c, p in top) + f"   P(computer) {b['present']:.3f}")


def main():
    r = explore()
    print(r["kb"], r["map"])
    print("updates:", ", ".join(f"{u.kind} ({u.iterations} BP passes)" for u in r["reports"]))
    show("before the computer at place 9:", r["before"], r["map"])
    show("after:", r["after"], r["map"])
    area = next(a for a in r["map"].areas if 9 in r["map"].area_places(a))
    for category in ("kitchen", "doubleoffice"):
        p = r["map"].presence_given_category("computer", category)
        print(f"P(a computer | {category}) from the knowledge: {p:.3f}")
    before, after = r["before"][area]["category"]["kitchen"], r["after"][area]["category"]["kitchen"]
    print(f"P(area {area} is a kitchen): {before:.3f} -> {after:.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
