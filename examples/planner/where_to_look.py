#!/usr/bin/env python3
"""Where to look for an object: a minimal planner client of loci's Python module.

Loads the knowledge base and an instance file into a conceptual map, then ranks the
areas for searching an object class by P(at least one there), discounted by the
distance from the robot to the area's centre:  score = P(present) * exp(-d / scale).

  PYTHONPATH=build/python examples/planner/where_to_look.py cerealbox \\
      --instances examples/map/instances-example.json --at 0 0
"""
import argparse
import json
import math
import sys

import loci


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("object_class", help="what to look for, e.g. cerealbox")
    ap.add_argument("--kb", action="append", help="knowledge files, generic first (default: the shipped one)")
    ap.add_argument("--instances", required=True, help="instance file (docs/map-instances-json.md)")
    ap.add_argument("--at", nargs=2, type=float, default=[0.0, 0.0], metavar=("X", "Y"), help="robot position (m)")
    ap.add_argument("--scale", type=float, default=10.0, help="distance discount scale (m)")
    ap.add_argument("--json", action="store_true", help="print JSON")
    a = ap.parse_args(argv)
    if not a.scale > 0:
        ap.error("--scale must be > 0")

    kb = loci.KnowledgeBase(a.kb or [loci.KnowledgeBase.default_file()])
    if a.object_class not in kb.object_classes:
        ap.error(f"unknown object class {a.object_class!r}; the knowledge has {', '.join(kb.object_classes)}")
    m = loci.ConceptualMap(kb)
    try:
        m.apply_file(a.instances)
    except loci.Error as e:
        print(f"where_to_look: error: {e}", file=sys.stderr)
        return 1

    labels = m.map_labelling()
    rows = []
    for area in m.areas:
        pts = [m.place_position(p) for p in m.area_places(area)]
        cx = sum(x for x, _ in pts) / len(pts)
        cy = sum(y for _, y in pts) / len(pts)
        d = math.hypot(cx - a.at[0], cy - a.at[1])
        p = m.presence(area, a.object_class)
        rows.append({"area": area, "category": labels[area], "p_present": p, "distance": d,
                     "score": p * math.exp(-d / a.scale)})
    rows.sort(key=lambda r: -r["score"])
    if a.json:
        print(json.dumps({"object_class": a.object_class, "ranking": rows}, indent=2))
        return 0
    print(f"where to look for a {a.object_class} (robot at {a.at[0]:g}, {a.at[1]:g}):")
    print(f"{'area':>4}  {'MAP category':<18}{'P(present)':>10}{'distance':>10}{'score':>8}")
    for r in rows:
        print(f"{r['area']:>4}  {r['category']:<18}{r['p_present']:>10.3f}{r['distance']:>9.1f}m{r['score']:>8.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
