"""examples/models (the model language, written from scratch) through the loci CLI: `loci
check` accepts flat.loci, and `loci query --json` (junction tree) gives the marginals
that an enumeration written here gives; loopy BP comes near them; the parameter file
cosy.yaml changes them as the enumeration with its values does, and a misspelt --query
is an error. The enumeration restates flat.loci's tables on purpose: it is the
independent reading of what the model says.

usage: test_model_example.py SOURCE_DIR LOCI_CLI
"""
import itertools
import json
import math
import subprocess
import sys

CATEGORIES = ["kitchen", "office", "corridor"]
PRIOR = [0.3, 0.4, 0.3]
FIXED_NEIGHBOURS = {("kitchen", "kitchen"): 0.1, ("office", "office"): 0.5, ("corridor", "corridor"): 0.5}
P_MUG = {"kitchen": 0.6, "office": 0.2, "corridor": 0.05}
HAS_KITCHEN = 0.9


def enumerate_flat(instances, params):
    """Marginals {variable name: [p per state]} of flat.loci grounded on `instances`, with
    the parameters {"a/b": value} for the neighbours' default entries."""
    rooms = instances["instances"]["Room"]
    doors = instances["relations"]["door"]
    soft = {d["args"][0]: d["p"] for d in instances["evidence"]["detected"]}
    names = [f"category({r})" for r in rooms] + [f"mug({r})" for r in rooms]
    sums = {n: [0.0] * (3 if n.startswith("category") else 2) for n in names}
    z = 0.0
    for cats in itertools.product(range(3), repeat=len(rooms)):
        cat = {r: CATEGORIES[c] for r, c in zip(rooms, cats)}
        base = math.prod(PRIOR[c] for c in cats)
        for a, b in doors:
            pair = (cat[a], cat[b])
            base *= FIXED_NEIGHBOURS.get(pair, params.get(f"{pair[0]}/{pair[1]}", 1.0))
        base *= HAS_KITCHEN if "kitchen" in cat.values() else 1.0 - HAS_KITCHEN
        for mugs in itertools.product(range(2), repeat=len(rooms)):
            w = base
            for r, m in zip(rooms, mugs):
                p = P_MUG[cat[r]]
                w *= p if m else 1.0 - p
                if r in soft:
                    w *= soft[r] if m else 1.0 - soft[r]
            z += w
            for r, c in zip(rooms, cats):
                sums[f"category({r})"][c] += w
            for r, m in zip(rooms, mugs):
                sums[f"mug({r})"][m] += w
    return {n: [s / z for s in v] for n, v in sums.items()}, math.log(z)


def loci(cli, *args, json_out=True):
    r = subprocess.run([cli, *args] + (["--json"] if json_out else []), capture_output=True, text=True)
    return r.returncode, (json.loads(r.stdout) if json_out and r.returncode == 0 else r.stdout + r.stderr)


def assert_close(got, want, tol, what):
    assert set(got) == set(want), (what, sorted(got), sorted(want))
    for n in want:
        assert all(abs(g - w) <= tol for g, w in zip(got[n], want[n])) and len(got[n]) == len(want[n]), \
            (what, n, got[n], want[n])


def main():
    src, cli = sys.argv[1], sys.argv[2]
    model, inst, cosy = (f"{src}/examples/models/{f}" for f in ("flat.loci", "flat.json", "cosy.yaml"))
    code, out = loci(cli, "check", model, json_out=False)
    assert code == 0, out
    instances = json.load(open(inst))

    want, log_z = enumerate_flat(instances, {})
    code, jt = loci(cli, "query", model, "--instances", inst)
    assert code == 0, jt
    assert_close(jt["marginals"], want, 1e-9, "jt")
    assert abs(jt["log_z"] - log_z) < 1e-9, (jt["log_z"], log_z)
    code, bp = loci(cli, "query", model, "--instances", inst, "--method", "bp")
    assert code == 0 and bp["converged"], bp
    assert_close(bp["marginals"], want, 0.05, "bp")
    gap = max(abs(g - w) for n in want for g, w in zip(bp["marginals"][n], want[n]))
    assert gap > 1e-6, "the model has loops: BP should not be exact here"

    params = {"kitchen/corridor": 2.0, "kitchen/office": 0.5, "office/corridor": 2.0, "office/kitchen": 0.5,
              "corridor/kitchen": 2.0, "corridor/office": 2.0}  # cosy.yaml
    cosy_want, _ = enumerate_flat(instances, params)
    code, got = loci(cli, "query", model, "--instances", inst, "--kb", cosy, "--query", "mug(room3)",
                     "--query", "category(room4)")
    assert code == 0, got
    assert_close(got["marginals"], {n: cosy_want[n] for n in ("mug(room3)", "category(room4)")}, 1e-9, "cosy")
    assert abs(cosy_want["category(room4)"][0] - want["category(room4)"][0]) > 1e-3, "cosy.yaml changes nothing"

    code, out = loci(cli, "query", model, "--instances", inst, "--query", "mug(room9)")
    assert code != 0 and "mug(room9)" in out, (code, out)
    print(f"examples/models: jt matches the enumeration, bp within {gap:.2e}, cosy.yaml as enumerated")
    return 0


if __name__ == "__main__":
    sys.exit(main())
