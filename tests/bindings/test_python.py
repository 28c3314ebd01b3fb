"""The Python module against brute-force enumeration written here in plain Python."""
import itertools
import math
import sys

import loci


def brute_marginals(cards, factors, clamp):
    z = 0.0
    marg = [[0.0] * c for c in cards]
    for x in itertools.product(*[range(c) for c in cards]):
        if any(x[v] != s for v, s in clamp.items()):
            continue
        w = 1.0
        for vars_, values in factors:
            idx, stride = 0, 1
            for v in vars_:
                idx += x[v] * stride
                stride *= cards[v]
            w *= values[idx]
        z += w
        for v, s in enumerate(x):
            marg[v][s] += w
    return [[p / z for p in m] for m in marg], math.log(z)


def main():
    g = loci.FactorGraph()
    cards = [2, 3, 2]
    for i, c in enumerate(cards):
        g.add_variable(f"x{i}", [f"s{k}" for k in range(c)])
    factors = [([0, 1], [0.5, 1.0, 2.0, 0.1, 0.0, 3.0]), ([1, 2], [1.0, 2.0, 0.5, 0.5, 4.0, 1.0]), ([0], [1.0, 3.0])]
    for vars_, values in factors:
        g.add_factor(vars_, values)
    r = loci.infer(g, evidence={"x2": "s1"}, method=loci.Method.JunctionTree, map=True)
    expected, log_z = brute_marginals(cards, factors, {2: 1})
    for got, want in zip(r.marginals, expected):
        for a, b in zip(got, want):
            assert abs(a - b) < 1e-10, (got, want)
    assert abs(r.log_z - log_z) < 1e-10, (r.log_z, log_z)
    assert r.map is not None and r.map.feasible
    try:
        loci.infer(g, evidence={"x2": "nope"})
    except loci.InvalidArgument as e:
        assert "nope" in str(e)
    else:
        raise AssertionError("expected InvalidArgument")
    try:
        loci.infer(g, evidence={"x2": "s1"}, methd=loci.Method.LoopyBP)
    except TypeError:
        pass
    else:
        raise AssertionError("a misspelt option must be rejected")
    print("python bindings: 4 checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
