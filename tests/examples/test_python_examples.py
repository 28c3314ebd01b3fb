"""The Python worked examples (examples/python; docs/examples.md): each runs as a script
and exits 0, and what its functions return is checked against a second path: the
occupancy grid's junction tree against its own numpy enumeration and BP near it, the
conceptual map's beliefs (after the file, and after the later detection, which must move them) against `loci
map run --json` on the same documents as one file, the scene against `loci scene --json`.

usage: test_python_examples.py SOURCE_DIR LOCI_CLI
"""
import importlib.util
import json
import os
import subprocess
import sys
import tempfile

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "bindings"))
from python_checks import cli_json  # noqa: E402


def example(src, name):
    """Runs examples/python/NAME.py as a script (it must exit 0), then imports it."""
    path = os.path.join(src, "examples", "python", name + ".py")
    r = subprocess.run([sys.executable, path], capture_output=True, text=True)
    assert r.returncode == 0 and r.stdout, (name, r.returncode, r.stdout, r.stderr)
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def check_occupancy_grid(src):
    s = example(src, "occupancy_grid").solve()
    assert s["exact_map"].shape == (2, 3)
    assert np.allclose(s["exact_map"], s["enumerated_map"], atol=1e-10, rtol=0)
    # Strong coupling on short loops: BP is off by a few hundredths here.
    assert s["bp"].converged and np.allclose(s["bp_map"], s["exact_map"], atol=0.1, rtol=0)
    assert np.abs(s["bp_map"] - s["exact_map"]).max() > 1e-6, "a grid has loops: BP is not exact"
    # The sensor said "occupied" at (0, 0) and "free" at (0, 2): the beliefs follow.
    assert s["exact_map"][0, 0] > 0.5 > s["exact_map"][0, 2]


def assert_like_cli(got, want):
    """The example's {area: beliefs} against `loci map run --json`'s areas."""
    assert sorted(got) == [a["id"] for a in want["areas"]]
    for area in want["areas"]:
        mine = got[area["id"]]
        assert mine["map"] == area["map"], (area["id"], mine["map"], area["map"])
        for c, p in area["category"].items():
            assert abs(mine["category"][c] - p) < 1e-6, (area["id"], c, mine["category"][c], p)
        assert abs(mine["present"] - area["objects"]["computer"]["present"]) < 1e-6


def check_conceptual_map(src, cli):
    ex = example(src, "conceptual_map")
    r = ex.explore()
    kb = ["--kb", r["kb"].files[0], "--kb", ex.SITE]
    assert_like_cli(r["before"], cli_json(cli, "map", "run", *kb, "--instances", ex.INSTANCES))
    assert r["reports"][1].kind == "evidence", r["reports"][1].as_dict()
    doc = json.load(open(ex.INSTANCES))
    doc["detections"] += ex.MORE["detections"]  # both documents as one file
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "instances.json")
        json.dump(doc, open(path, "w"))
        assert_like_cli(r["after"], cli_json(cli, "map", "run", *kb, "--instances", path))
    # Computers are rarer in kitchens than in offices: seeing one makes a kitchen less likely.
    area = next(a for a in r["map"].areas if 9 in r["map"].area_places(a))
    assert r["after"][area]["present"] > r["before"][area]["present"]
    assert r["after"][area]["category"]["kitchen"] < r["before"][area]["category"]["kitchen"]


def check_scene(src, cli):
    ex = example(src, "scene")
    got = ex.reason()
    want = cli_json(cli, "scene", ex.SCENE)
    assert got["description"] == want["description"] and got["method"] == want["method"]
    key = lambda r: (r["relation"], tuple(r["args"]))
    wanted = {key(r): r for r in want["relations"]}
    assert len(wanted) == len(got["relations"]) > 0
    for rel in got["relations"]:
        assert abs(rel["marginal"] - wanted[key(rel)]["marginal"]) < 1e-9 and rel["map"] == wanted[key(rel)]["map"]


def main():
    src, cli = sys.argv[1], sys.argv[2]
    check_occupancy_grid(src)
    check_conceptual_map(src, cli)
    check_scene(src, cli)
    print("examples/python: occupancy_grid, conceptual_map and scene checked")
    return 0


if __name__ == "__main__":
    sys.exit(main())
