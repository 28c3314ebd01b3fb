#!/usr/bin/env python3
"""Worked example: reasoning about a perceived scene from Python.

A camera saw a book, a box and a table (examples/scenes/book_in_box_on_table.json:
each object's pose and shape). reason_scene perceives ON and IN for every ordered pair
of objects, grounds the spatial axioms (models/spatial_axioms.loci) with those
perceptions as evidence, and returns the most probable world, every relation's
probability and a description in words, as `loci scene --json` prints it. The document
is passed here as a dict; JSON text works too.

  PYTHONPATH=build/python python3 examples/python/scene.py
"""
import json
import os
import sys

import loci

EXAMPLES = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SCENE = os.path.join(EXAMPLES, "scenes", "book_in_box_on_table.json")


def reason(method="auto"):
    """The scene reasoner's answer ('auto' picks exact enumeration for small scenes)."""
    with open(SCENE) as f:
        perception = json.load(f)
    return loci.reason_scene(perception, method=method)


def main():
    r = reason()
    print(f"method: {r['method']}; the most probable world: {', '.join(r['description'])}")
    print(f"log P(that world) = {r['map_log_probability']:.4f}")
    print("P(relation) for every ordered pair, most probable first:")
    for rel in sorted(r["relations"], key=lambda x: -x["marginal"]):
        mark = "*" if rel["map"] else " "
        print(f"  {mark} {rel['relation']}({', '.join(rel['args'])}) {rel['marginal']:.4f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
